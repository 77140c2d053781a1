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

// Instance facts for a rule set checked already (a .fasb's, issue 16): the init blocks of
// `program` checked against `shapes` with the diagnostics a whole compilation gives them. New
// symbols are interned in `symbols`, which holds the rule set's. Nothing when there is an error.
std::optional<std::vector<Fact>> check_facts(const ast::Program& program, std::vector<Shape> shapes,
                                             SymbolTable& symbols, const SourceManager& sources, Diagnostics& diags);

// The value of a literal, its symbol or string interned in `symbols`.
Value literal_value(const ast::Literal& lit, SymbolTable& symbols);

}  // namespace fas::sema
