// The fast path for fact files (fact_scanner.h). It lexes as grammar/Fas.g4 does (longest
// match, tokens may touch: `1e5` is the integer 1 and the symbol e5) and builds the tree as
// FasBuilder does: a tuple's location spans its parentheses when they are on one line, else its
// '('; a field's spans its token.
#include "parse/fact_scanner.h"

#include <charconv>
#include <string_view>
#include <vector>

namespace fas::parse {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool is_ident(char c) { return is_ident_start(c) || is_digit(c); }

// Reads a file of init blocks and hands each tuple's fields, literals and places, to `sink`:
// sink.tuple(loc, literals, places) returns false to stop. Sink::kAscii: decline a file with a
// byte outside ASCII (a sink that reports columns, which ANTLR counts in code points).
template <class Sink>
class Scanner {
 public:
  Scanner(std::string_view text, SourceId file, Sink& sink) : text_(text), file_(file), sink_(sink) {}

  // True when the whole file was read and the sink took every tuple.
  bool scan() {
    reserve();
    for (;;) {
      if (!skip_space()) return false;
      if (at_end()) return !Sink::kAscii || ascii_;
      if (!is_ident_start(peek())) return false;
      std::size_t start = pos_;
      skip_ascii(is_ident);
      if (text_.substr(start, pos_ - start) != "init") return false;
      if (!skip_space() || at_end() || peek() != '{') return false;
      advance();
      if (!init_block()) return false;
    }
  }

 private:
  // Room for every tuple and field at once: a million facts grown by doubling would hold the
  // old and the new arrays at once (the tree's peak). Counts '(' and the starts of words, so
  // comments and strings count too: an upper bound.
  void reserve() {
    std::size_t tuples = 0, words = 0;
    bool gap = true;
    for (char c : text_) {
      bool space = c == ' ' || c == '\t' || c == '\r' || c == '\n';
      if (c == '(') ++tuples;
      else if (gap && !space && c != ')') ++words;
      gap = space || c == '(';
    }
    sink_.reserve(tuples, words);
  }

  bool init_block() {
    for (;;) {
      if (!skip_space() || at_end()) return false;
      if (peek() == '}') {
        advance();
        return true;
      }
      if (peek() != '(') return false;
      if (!tuple()) return false;
    }
  }

  bool tuple() {
    std::size_t n = 0;
    Loc loc = Sink::kLocs ? here(1) : Loc{};
    std::size_t open = pos_;
    std::uint32_t open_line = line_;
    advance();
    for (;;) {
      if (!skip_space() || at_end()) return false;
      char c = peek();
      if (c == ')') {
        if (line_ == open_line) loc.len = static_cast<std::uint32_t>(pos_ - open + 1);
        advance();
        return sink_.tuple(loc, std::span<const ast::Literal>(lits_.data(), n), std::span<const Loc>(locs_.data(), n));
      }
      if (n == lits_.size()) {
        lits_.emplace_back();
        locs_.emplace_back();
      }
      ast::Literal& lit = lits_[n];
      Loc& at = locs_[n];
      if constexpr (Sink::kLocs) at = here(0);
      lit.text.clear();  // as the grammar's literal: the fields of other kinds empty
      lit.i = 0;
      lit.d = 0;
      std::size_t start = pos_;
      if (is_ident_start(c)) {
        skip_ascii(is_ident);
        if (!at_end() && peek() == '(') return false;  // a call
        lit.kind = ast::LitKind::Symbol;
        lit.text.assign(text_.substr(start, pos_ - start));
      } else if (is_digit(c) || (c == '-' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
        if (!number(lit)) return false;
      } else if (c == '"') {
        if (!string(lit)) return false;
      } else {
        return false;  // a variable, a nested tuple, an operator: the full grammar's
      }
      if constexpr (Sink::kLocs) at.len = static_cast<std::uint32_t>(pos_ - start);
      ++n;
    }
  }

  bool number(ast::Literal& lit) {
    std::size_t start = pos_;
    if (peek() == '-') advance();
    skip_ascii(is_digit);
    bool decimal = false;
    if (pos_ + 1 < text_.size() && peek() == '.' && is_digit(text_[pos_ + 1])) {
      decimal = true;
      advance();
      skip_ascii(is_digit);
      if (!at_end() && (peek() == 'e' || peek() == 'E')) {
        std::size_t e = pos_ + 1;
        if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
        if (e < text_.size() && is_digit(text_[e])) {
          pos_ = e;
          skip_ascii(is_digit);
        }
      }
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    if (decimal) {
      lit.kind = ast::LitKind::Decimal;
      auto [p, ec] = std::from_chars(first, last, lit.d);
      return ec == std::errc() && p == last;  // out of range: the full parse reports it
    }
    lit.kind = ast::LitKind::Int;
    auto [p, ec] = std::from_chars(first, last, lit.i);
    return ec == std::errc() && p == last;
  }

  bool string(ast::Literal& lit) {
    lit.kind = ast::LitKind::String;
    advance();
    for (;;) {
      if (at_end()) return false;
      char c = peek();
      if (c == '"') {
        advance();
        return true;
      }
      if (c == '\r' || c == '\n') return false;
      if (c == '\\') {
        if (pos_ + 1 >= text_.size()) return false;
        char x = text_[pos_ + 1];
        if (x != '"' && x != '\\' && x != 'n' && x != 't') return false;
        lit.text += x == 'n' ? '\n' : x == 't' ? '\t' : x;
        advance();
        advance();
        continue;
      }
      lit.text += c;
      advance();
    }
  }

  // Skips white space and comments; false on an unterminated block comment.
  bool skip_space() {
    while (!at_end()) {
      char c = peek();
      if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else if (c == '\n') {
        advance();
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (!at_end() && peek() != '\n' && peek() != '\r') advance();
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        advance();
        advance();
        for (;;) {
          if (pos_ + 1 >= text_.size()) return false;
          if (peek() == '*' && text_[pos_ + 1] == '/') break;
          advance();
        }
        advance();
        advance();
      } else {
        return true;
      }
    }
    return true;
  }

  [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
  [[nodiscard]] char peek() const { return text_[pos_]; }

  // One byte on. A non-ASCII byte stops a sink that reports columns at the end (kAscii): ANTLR
  // counts columns in code points, this scanner in bytes.
  void advance() {
    char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      line_start_ = pos_;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      ascii_ = false;
    }
  }

  // Past the bytes `is` takes from here on: ASCII ones, none of them a line break (letters,
  // digits), so neither the line nor the ASCII flag changes.
  template <class Is>
  void skip_ascii(Is is) {
    const char* p = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    while (p != end && is(*p)) ++p;
    pos_ = static_cast<std::size_t>(p - text_.data());
  }

  [[nodiscard]] Loc here(std::uint32_t len) const {
    return Loc{file_, line_, static_cast<std::uint32_t>(pos_ - line_start_ + 1), len};
  }

  std::string_view text_;
  SourceId file_;
  Sink& sink_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  std::uint32_t line_ = 1;
  bool ascii_ = true;
  // The tuple being scanned: its fields so far (a literal's text keeps its room between tuples).
  std::vector<ast::Literal> lits_;
  std::vector<Loc> locs_;
};

// The syntax tree FasBuilder would build.
struct TreeSink {
  static constexpr bool kAscii = true;
  static constexpr bool kLocs = true;
  ast::FasFile out;

  void reserve(std::size_t tuples, std::size_t words) {
    out.init.reserve(tuples);
    out.exprs.reserve(words);
  }
  bool tuple(Loc loc, std::span<const ast::Literal> lits, std::span<const Loc> locs) {
    ast::Tuple t;
    t.loc = loc;
    t.fields.reserve(lits.size());  // sized once
    for (std::size_t i = 0; i < lits.size(); ++i) {
      ast::Expr& e = out.exprs.emplace_back();
      e.kind = ast::ExprKind::Literal;
      e.loc = locs[i];
      e.lit = lits[i];
      t.fields.push_back(ast::ExprId::from_index(out.exprs.size() - 1));
    }
    out.init.push_back(std::move(t));
    return true;
  }
};

struct VisitorSink {
  static constexpr bool kAscii = false;
  static constexpr bool kLocs = false;  // the visitor takes literals only
  FactVisitor& visitor;

  void reserve(std::size_t tuples, std::size_t words) { visitor.reserve(tuples, words); }
  bool tuple(Loc, std::span<const ast::Literal> lits, std::span<const Loc>) { return visitor.fact(lits); }
};

}  // namespace

std::optional<ast::FasFile> scan_fact_file(const SourceFile& source, SourceId file) {
  TreeSink sink;
  sink.out.file = file;
  if (!Scanner<TreeSink>(source.text, file, sink).scan()) return std::nullopt;
  return std::move(sink.out);
}

bool scan_fact_literals(const SourceFile& source, FactVisitor& visitor) {
  VisitorSink sink{visitor};
  return Scanner<VisitorSink>(source.text, SourceId(), sink).scan();
}

}  // namespace fas::parse
