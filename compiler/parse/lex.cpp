#include "parse/lex.h"

#include "AogLexer.h"
#include "FasLexer.h"

namespace fas::parse {

namespace {

template <class Lexer, class Classify>
std::vector<SourceToken> lex(const std::string& text, Classify&& classify) {
  antlr4::ANTLRInputStream input(text);
  Lexer lexer(&input);
  lexer.removeErrorListeners();
  std::vector<SourceToken> out;
  for (auto t = lexer.nextToken(); t->getType() != antlr4::Token::EOF; t = lexer.nextToken()) {
    SourceToken s;
    s.text = t->getText();
    s.line = static_cast<std::uint32_t>(t->getLine());
    s.col = static_cast<std::uint32_t>(t->getCharPositionInLine()) + 1;
    s.kind = classify(t->getType());
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::vector<SourceToken> lex_fas(const std::string& text) {
  using L = grammar::FasLexer;
  using K = SourceToken::Kind;
  return lex<L>(text, [](std::size_t type) {
    switch (type) {
      case L::LINE_COMMENT: return K::LineComment;
      case L::BLOCK_COMMENT: return K::BlockComment;
      case L::VAR:
      case L::ID:
      case L::INT:
      case L::DECIMAL:
      case L::STRING: return K::Word;
      case L::CALL: return K::Call;
      case L::IMPORT: case L::PRIORITIES: case L::STATES: case L::INIT: case L::RULE: case L::PRE:
      case L::DELETE: case L::ADD: case L::ACTION: case L::DELAY: case L::PRIORITY: case L::UNCONDITIONAL:
      case L::EVERY: case L::KW_NULL: case L::GOAL: case L::NOT: case L::PLAN: case L::HEURISTIC:
      case L::HELD: case L::UNITS: case L::ROBOTS: case L::FETCH: case L::OP_TIME: return K::Keyword;
      case antlr4::Token::INVALID_TYPE: return K::Error;
      default: return K::Punct;
    }
  });
}

std::vector<SourceToken> lex_aog(const std::string& text) {
  using L = grammar::AogLexer;
  using K = SourceToken::Kind;
  return lex<L>(text, [](std::size_t type) {
    switch (type) {
      case L::LINE_COMMENT: return K::LineComment;
      case L::ID:
      case L::INT:
      case L::DECIMAL: return K::Word;
      case L::GRAPH: case L::PARTS: case L::NODE: case L::OP: case L::WEIGHT: case L::TIME: return K::Keyword;
      case antlr4::Token::INVALID_TYPE: return K::Error;
      default: return K::Punct;
    }
  });
}

}  // namespace fas::parse
