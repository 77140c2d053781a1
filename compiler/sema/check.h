// The check phase: the loaded syntax trees in, the checked program out. Every error is
// reported (the checker goes on after one); the program is returned only when there is none.
#pragma once

#include <optional>

#include "ast/ast.h"
#include "diag/diagnostic.h"
#include "sema/checked.h"

namespace fas::sema {

// `only_ops` restricts the graph facts to those ops (all when empty).
std::optional<Program> check(const ast::Program& program, const SourceManager& sources,
                             Diagnostics& diags, const std::vector<std::string>& only_ops = {});

}  // namespace fas::sema
