// `fasc compile --dump=checked`: the checked program, deterministic, ids shown as #N.
#pragma once

#include <string>

#include "sema/checked.h"

namespace fas::sema {

std::string dump(const Program& program);

}  // namespace fas::sema
