// The back end as one call: the checked program lowered to the rule IR, then built into a
// RETE network: the compiled rule set a session runs.
#pragma once

#include "detail/compiled_rules.h"
#include "ir/join_order.h"
#include "sema/checked.h"

namespace fas {

// `join_order`: the network joins each rule's patterns in the order the compiler chooses
// (ir/join_order.h), or as written.
CompiledRules compile_rule_set(const sema::Program& program, ir::JoinOrder join_order = ir::JoinOrder::Optimised);

}  // namespace fas
