// Collects ANTLR's lexer and parser errors as diagnostics with readable messages.
#pragma once

#include <antlr4-runtime.h>

#include "diag/diagnostic.h"

namespace fas::parse {

class ErrorListener : public antlr4::BaseErrorListener {
 public:
  ErrorListener(SourceId file, Diagnostics& diags) : file_(file), diags_(diags) {}

  void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending, size_t line,
                   size_t col, const std::string& msg, std::exception_ptr e) override;

 private:
  SourceId file_;
  Diagnostics& diags_;
  std::size_t last_line_ = 0, last_col_ = static_cast<std::size_t>(-1);
};

// Replaces the default console listeners of a lexer and parser with `listener`.
void attach(antlr4::Lexer& lexer, antlr4::Parser& parser, ErrorListener& listener);

// The location of a token, and of a rule's text from its first token (to the end of its last
// when both are on one line).
Loc loc_of(SourceId file, const antlr4::Token* t);
Loc loc_of(SourceId file, antlr4::ParserRuleContext* ctx);
Loc loc_of(SourceId file, antlr4::tree::TerminalNode* node);

}  // namespace fas::parse
