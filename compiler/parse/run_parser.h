// Runs a generated ANTLR lexer and parser over one source file with our error listener, then a
// builder over the tree. A tree with syntax errors is not built: it would only give misleading
// follow-on diagnostics.
#pragma once

#include "parse/error_listener.h"
#include "source/source_manager.h"

namespace fas::parse {

template <class Lexer, class Parser, class Out, class Build>
Out run_parser(const SourceManager& sources, SourceId file, Diagnostics& diags, Build&& build) {
  antlr4::ANTLRInputStream input(sources.get(file).text);
  Lexer lexer(&input);
  antlr4::CommonTokenStream tokens(&lexer);
  Parser parser(&tokens);
  ErrorListener listener(file, diags);
  attach(lexer, parser, listener);
  int before = diags.error_count();
  auto* tree = parser.file();
  if (diags.error_count() > before) {
    Out empty;
    empty.file = file;
    return empty;
  }
  return build(tree);
}

}  // namespace fas::parse
