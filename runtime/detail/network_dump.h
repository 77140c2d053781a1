// Deterministic text of a compiled rule set's network (`fasc compile --dump=rete`), its Graphviz
// form (`--dot`), and the text of one runtime expression (slots as L<level>[<field>]).
#pragma once

#include <span>
#include <string>

#include "detail/compiled_rules.h"

namespace fas {

std::string expr_text(std::span<const Expr> exprs, const SymbolTable& symbols, ExprId id);
std::string alpha_text(const AlphaNode& a, const SymbolTable& symbols);
std::string dump_network(const CompiledRules& rs);
std::string network_dot(const CompiledRules& rs);

}  // namespace fas
