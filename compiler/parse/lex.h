// The tokens of a source file, comments included, for tools that work on the text as written
// (`fasc fmt`). The parser never sees comments (they are on the lexer's hidden channel); this
// lists them in place. No ANTLR header is included here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fas::parse {

struct SourceToken {
  enum class Kind : std::uint8_t {
    Keyword,   // a keyword token (`rule`, `pre`, `op`, ...): reserved where a declaration may start
    Word,      // a symbol, variable, number, string
    Call,      // a function name glued to its '(' (`uniform(`)
    Punct,     // ( ) { } , ; : and the operators
    LineComment,
    BlockComment,
    Error,     // a character the lexer does not accept
  };
  Kind kind = Kind::Word;
  std::string text;
  std::uint32_t line = 0, col = 0;  // 1-based, as in diagnostics
};

// Every token of `text` in order, with its position.
std::vector<SourceToken> lex_fas(const std::string& text);
std::vector<SourceToken> lex_aog(const std::string& text);

}  // namespace fas::parse
