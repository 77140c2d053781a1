// The graph checks of spec/aog.md: an .aog syntax tree in, a Graph out (nothing on errors).
#pragma once

#include <optional>

#include "detail/graph.h"
#include "ast/ast.h"
#include "diag/diagnostic.h"

namespace fas::andor {

std::optional<Graph> check_graph(const ast::AogFile& file, Diagnostics& diags);

}  // namespace fas::andor
