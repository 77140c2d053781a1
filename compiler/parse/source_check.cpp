#include "parse/source_check.h"

#include <array>

#include <fmt/format.h>

#include "detail/utf8.h"


namespace fas::parse {


namespace {
// Bytes that need nothing of the loop below but a column: ASCII, printable, and none of what
// starts a comment or a string, opens or closes a bracket, or is a blank or a minus (a run of
// minus signs with blanks between nests). A data file is mostly these, a run at a time.
constexpr std::array<bool, 256> kPlain = [] {
  std::array<bool, 256> t{};
  for (int c = 0x21; c < 0x7F; ++c) t[c] = true;
  for (char c : {'/', '"', '(', ')', '[', ']', '{', '}', '-'}) t[static_cast<unsigned char>(c)] = false;
  return t;
}();
}  // namespace

bool check_source(const SourceManager& sources, SourceId file, Lexicon lex, Diagnostics& diags) {
  const SourceFile& f = sources.get(file);
  const std::string& text = f.text;
  std::uint32_t line = 1, col = 1;
  auto here = [&](std::uint32_t len = 1) { return Loc{file, line, col, len}; };
  int depth = 0, minus_run = 0;
  enum class In { Code, LineComment, BlockComment, String } in = In::Code;
  Loc comment_start;
  for (std::size_t p = 0; p < text.size();) {
    if (in == In::Code && kPlain[static_cast<unsigned char>(text[p])]) {
      std::size_t q = p + 1;
      while (q < text.size() && kPlain[static_cast<unsigned char>(text[q])]) ++q;
      col += static_cast<std::uint32_t>(q - p);
      p = q;
      minus_run = 0;
      continue;
    }
    std::size_t n = utf8_sequence_length(text, p);
    if (n == 0) {
      diags.report(DiagKind::InvalidEncoding, here(),
                   fmt::format("byte 0x{:02X} is not UTF-8: a source file is UTF-8 text", static_cast<unsigned char>(text[p])));
      return false;
    }
    auto c = static_cast<unsigned char>(text[p]);
    unsigned char next = p + 1 < text.size() ? static_cast<unsigned char>(text[p + 1]) : 0;
    switch (in) {
      case In::Code:
        if (c == '/' && next == '/') {
          in = In::LineComment;
        } else if (lex.block_comments && c == '/' && next == '*') {
          in = In::BlockComment;
          comment_start = here(2);
          p += 2;
          col += 2;
          continue;
        } else if (lex.strings && c == '"') {
          in = In::String;
        } else if (c == '(' || c == '[' || c == '{' || c == '-') {
          // A run of `-` with only blanks between is one more level each (`- - - x`).
          if (c == '-') ++minus_run;
          else ++depth;
          if (depth + minus_run > kMaxBracketDepth) {
            diags.report(DiagKind::NestingTooDeep, here(),
                         fmt::format("nested more than {} levels deep (brackets, calls and unary minus)", kMaxBracketDepth));
            return false;
          }
        } else if (c == ')' || c == ']' || c == '}') {
          if (depth > 0) --depth;
        }
        if (c != '-' && c != ' ' && c != '\t' && c != '\r' && c != '\n') minus_run = 0;
        break;
      case In::LineComment:
        if (c == '\n') in = In::Code;
        break;
      case In::BlockComment:
        if (c == '*' && next == '/') {
          in = In::Code;
          p += 2;
          col += 2;
          continue;
        }
        break;
      case In::String:
        if (c == '\\' && next != 0 && next != '\n') {
          p += 2;
          col += 2;
          continue;
        }
        if (c == '"' || c == '\n') in = In::Code;  // an unclosed string is the lexer's to report
        break;
    }
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    p += n;
  }
  if (in == In::BlockComment) {
    diags.report(DiagKind::UnterminatedComment, comment_start, "this block comment has no closing */");
    return false;
  }
  return true;
}

}  // namespace fas::parse
