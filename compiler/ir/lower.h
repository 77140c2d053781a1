// The lowering phase: the checked program in, the rule IR out.
#pragma once

#include "ir/rule_ir.h"
#include "sema/checked.h"

namespace fas::ir {

Program lower(const sema::Program& program);

}  // namespace fas::ir
