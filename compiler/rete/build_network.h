// The network phase: the rule IR in, a compiled rule set out. Patterns of the same arity and
// constant tests share one alpha memory; rules that begin with the same conditions share those
// nodes; each rule (and the goal) ends in a terminal node of its own.
#pragma once

#include "detail/compiled_rules.h"
#include "ir/rule_ir.h"

namespace fas::rete {

CompiledRules build_network(const ir::Program& program);

}  // namespace fas::rete
