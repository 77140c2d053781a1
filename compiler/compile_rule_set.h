// The back end as one call: the checked program lowered to the rule IR, then built into a
// RETE network: the compiled rule set a session runs.
#pragma once

#include "detail/compiled_rules.h"
#include "sema/checked.h"

namespace fas {

CompiledRules compile_rule_set(const sema::Program& program);

}  // namespace fas
