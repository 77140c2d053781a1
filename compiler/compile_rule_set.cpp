#include "compile_rule_set.h"

#include "ir/lower.h"
#include "rete/build_network.h"

namespace fas {

CompiledRules compile_rule_set(const sema::Program& program, ir::JoinOrder join_order) {
  return rete::build_network(ir::lower(program, join_order));
}

}  // namespace fas
