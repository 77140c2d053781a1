// The parse phase: source text in, syntax tree out. Syntax errors go to `diags`; the tree then
// holds what could be recovered. No ANTLR header is included here (they are costly to compile).
#pragma once

#include "ast/ast.h"
#include "diag/diagnostic.h"

namespace fas {

ast::FasFile parse_fas(const SourceManager& sources, SourceId file, Diagnostics& diags);
// The same through the full grammar only, without the fast path for fact files
// (parse/fact_scanner.h); the tests hold the two to the same trees.
ast::FasFile parse_fas_with_grammar(const SourceManager& sources, SourceId file, Diagnostics& diags);
ast::AogFile parse_aog(const SourceManager& sources, SourceId file, Diagnostics& diags);

}  // namespace fas
