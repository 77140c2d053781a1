// The lowering phase: the checked program in, the rule IR out.
#pragma once

#include "ir/join_order.h"
#include "ir/rule_ir.h"
#include "sema/checked.h"

namespace fas::ir {

Program lower(const sema::Program& program, JoinOrder join_order = JoinOrder::Optimised);

}  // namespace fas::ir
