// Runs a generated ANTLR lexer and parser over one source file with our error listener, then a
// builder over the tree. A tree with syntax errors is not built: it would only give misleading
// follow-on diagnostics. A file past kMaxGrammarBytes is not parsed at all (the grammar's memory
// is about 230 bytes a byte of input).
#pragma once

#include <fmt/format.h>

#include "parse/error_listener.h"
#include "parse/source_check.h"
#include "source/source_manager.h"

namespace fas::parse {

template <class Lexer, class Parser, class Out, class Build>
Out run_parser(const SourceManager& sources, SourceId file, Diagnostics& diags, Build&& build) {
  const SourceFile& f = sources.get(file);
  if (f.text.size() > kMaxGrammarBytes) {
    diags.report_file(DiagKind::InputTooLarge, f.path,
                      fmt::format("{} bytes: a rule or graph file may have at most {} MiB (a data file of ground "
                                  "init facts alone may be larger)",
                                  f.text.size(), kMaxGrammarBytes >> 20));
    Out empty;
    empty.file = file;
    return empty;
  }
  antlr4::ANTLRInputStream input(f.text);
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
