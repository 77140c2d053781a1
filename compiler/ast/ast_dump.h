// `fasc compile --dump=ast`: the tree as parsed, one construct a line, deterministic.
#pragma once

#include <string>

#include "ast/ast.h"

namespace fas::ast {

std::string dump(const Program& program, const SourceManager& sources);
// One expression as it would be written, binary operations fully parenthesised.
std::string expr_text(const FasFile& file, ExprId id);

}  // namespace fas::ast
