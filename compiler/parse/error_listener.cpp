#include "parse/error_listener.h"

#include <fmt/format.h>

namespace fas::parse {

namespace {

// How a token type reads in "expected ..." lists.
std::string describe(const antlr4::dfa::Vocabulary& vocab, std::size_t type) {
  if (type == antlr4::Token::EOF) return "end of file";
  std::string literal = vocab.getLiteralName(type);
  if (!literal.empty()) return literal;
  std::string sym = vocab.getSymbolicName(type);
  if (sym == "ID") return "a name";
  if (sym == "VAR") return "a variable";
  if (sym == "INT") return "an integer";
  if (sym == "DECIMAL") return "a decimal";
  if (sym == "STRING") return "a string";
  if (sym == "CALL") return "a function call";
  // A keyword with two spellings (PRE: 'pre' | 'precondition') has no literal name: it reads as a
  // user writes its first spelling.
  std::string word;
  for (char c : sym) word += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return "'" + word + "'";
}

std::string shown(const antlr4::Token* t) {
  if (t->getType() == antlr4::Token::EOF) return "end of file";
  return fmt::format("'{}'", t->getText());
}

}  // namespace

Loc loc_of(SourceId file, const antlr4::Token* t) {
  if (!t) return Loc{file, 1, 1, 1};
  std::uint32_t len = t->getType() == antlr4::Token::EOF || t->getStopIndex() < t->getStartIndex()
                          ? 1
                          : static_cast<std::uint32_t>(t->getStopIndex() - t->getStartIndex() + 1);
  return Loc{file, static_cast<std::uint32_t>(t->getLine()),
             static_cast<std::uint32_t>(t->getCharPositionInLine() + 1), len};
}

Loc loc_of(SourceId file, antlr4::ParserRuleContext* ctx) {
  Loc l = loc_of(file, ctx->getStart());
  const antlr4::Token* stop = ctx->getStop();
  if (stop && stop->getLine() == ctx->getStart()->getLine() &&
      stop->getStopIndex() >= ctx->getStart()->getStartIndex())
    l.len = static_cast<std::uint32_t>(stop->getStopIndex() - ctx->getStart()->getStartIndex() + 1);
  return l;
}

Loc loc_of(SourceId file, antlr4::tree::TerminalNode* node) {
  return node ? loc_of(file, node->getSymbol()) : Loc{file, 1, 1, 1};
}

void ErrorListener::syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending,
                                size_t line, size_t col, const std::string& msg,
                                std::exception_ptr) {
  // One error per place: recovery can report the same token twice.
  if (line == last_line_ && col == last_col_) return;
  last_line_ = line;
  last_col_ = col;
  Loc loc{file_, static_cast<std::uint32_t>(line), static_cast<std::uint32_t>(col + 1), 1};

  auto* parser = dynamic_cast<antlr4::Parser*>(recognizer);
  if (!parser || !offending) {
    // The lexer: msg is "token recognition error at: 'X...'".
    std::string text;
    auto q = msg.find('\'');
    if (q != std::string::npos) text = msg.substr(q + 1, msg.size() - q - 2);
    if (!text.empty() && text[0] == '"')
      diags_.report(DiagKind::InvalidToken, loc, "unterminated string (a string ends on its line with '\"')");
    else if (text.size() >= 2 && text.substr(0, 2) == "/*")
      diags_.report(DiagKind::InvalidToken, loc, "unterminated comment (a '/*' comment ends with '*/')");
    else if (text == "?")
      diags_.report(DiagKind::InvalidToken, loc, "'?' must be followed by a variable name (or '_')");
    else
      diags_.report(DiagKind::InvalidToken, loc, fmt::format("unexpected character '{}'", text.substr(0, 1)));
    return;
  }

  loc = loc_of(file_, offending);
  std::string message = fmt::format("unexpected {}", shown(offending));
  antlr4::misc::IntervalSet expected;
  try {
    expected = parser->getExpectedTokens();
  } catch (...) {
    // The expected set is a hint only; without it the message still says what was found.
  }
  std::vector<std::string> names;
  for (std::size_t t : expected.toList()) names.push_back(describe(parser->getVocabulary(), t));
  if (!names.empty() && names.size() <= 8) {
    message += "; expected ";
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i) message += i + 1 == names.size() ? " or " : ", ";
      message += names[i];
    }
  }
  diags_.report(DiagKind::SyntaxError, loc, std::move(message));
}

void attach(antlr4::Lexer& lexer, antlr4::Parser& parser, ErrorListener& listener) {
  lexer.removeErrorListeners();
  lexer.addErrorListener(&listener);
  parser.removeErrorListeners();
  parser.addErrorListener(&listener);
}

}  // namespace fas::parse
