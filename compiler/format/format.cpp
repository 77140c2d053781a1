#include "format/format.h"

#include <optional>
#include <vector>

#include "parse/lex.h"

namespace fas {

namespace {

using parse::SourceToken;
using K = SourceToken::Kind;

bool is(const SourceToken& t, const char* text) { return t.text == text; }
bool is_comment(const SourceToken& t) { return t.kind == K::LineComment || t.kind == K::BlockComment; }

// What a block is the body of: it decides which tokens start a line inside it.
enum class Context { Rule, Heuristic, Graph, Other };

class Formatter {
 public:
  Formatter(std::vector<SourceToken> tokens, SourceKind kind) : t_(std::move(tokens)), kind_(kind) {
    match_braces();
  }

  std::string run() {
    std::size_t prev = kNone;  // the last token emitted, comments included
    std::size_t prev_code = kNone;
    bool break_next = false;   // after a line comment or an own-line comment
    for (std::size_t i = 0; i < t_.size(); ++i) {
      const SourceToken& tok = t_[i];
      bool in_one_line = !blocks_.empty() && blocks_.back().one_line;
      bool user_break = prev != kNone && tok.line > end_line(prev);
      bool blank = prev != kNone && tok.line > end_line(prev) + 1;
      bool brk = false;
      if (prev == kNone) {
        brk = false;
      } else if (is_comment(tok) && !user_break) {
        brk = false;  // a comment after code stays on its line
      } else if (break_next || is_comment(tok)) {
        brk = true;
      } else if (in_one_line && !closes_block(i)) {
        brk = false;
      } else if (is(tok, "{") || is(tok, ";") || is(tok, ",")) {
        brk = false;
      } else if (closes_block(i)) {
        brk = !one_line_[open_of_[i]];
      } else if (prev_code != kNone && opens_block(prev_code) && !one_line_[prev_code]) {
        brk = true;
      } else if (starts_line(i)) {
        brk = true;
      } else {
        brk = user_break;
      }
      break_next = false;

      if (closes_block(i)) {
        --depth_;
        blocks_.pop_back();
      }
      if (brk) {
        flush();
        // No blank line just inside a block's braces.
        bool after_open = prev_code != kNone && prev == prev_code && opens_block(prev_code);
        if (blank && !after_open && !closes_block(i) && !out_.empty()) out_ += "\n";
        indent_ = depth_ * 2 + (continues(i) ? 2 : 0);
      } else if (!line_.empty()) {
        if (is_comment(tok)) line_ += "  ";
        else if (!glued(prev_code, i)) line_ += " ";
      }
      line_ += tok.text;
      if (tok.kind == K::LineComment || (is_comment(tok) && brk)) break_next = true;

      if (!is_comment(tok)) {
        note_code(i);
        prev_code = i;
      }
      prev = i;
    }
    flush();
    return out_;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  struct Open {
    bool one_line;
    Context context;
  };

  // The line a token ends on (a block comment may span lines).
  [[nodiscard]] std::uint32_t end_line(std::size_t i) const {
    std::uint32_t n = t_[i].line;
    for (char c : t_[i].text) n += c == '\n';
    return n;
  }

  void match_braces() {
    close_of_.assign(t_.size(), kNone);
    open_of_.assign(t_.size(), kNone);
    std::vector<std::size_t> stack;
    for (std::size_t i = 0; i < t_.size(); ++i) {
      if (t_[i].kind != K::Punct) continue;
      if (is(t_[i], "{")) stack.push_back(i);
      if (is(t_[i], "}") && !stack.empty()) {
        close_of_[stack.back()] = i;
        open_of_[i] = stack.back();
        stack.pop_back();
      }
    }
    // A block written on one line with no comment inside stays so.
    one_line_.assign(t_.size(), 0);
    for (std::size_t open = 0; open < t_.size(); ++open) {
      std::size_t close = close_of_[open];
      if (close == kNone || t_[open].line != t_[close].line) continue;
      bool comment = false;
      for (std::size_t j = open; j < close && !comment; ++j) comment = is_comment(t_[j]);
      one_line_[open] = !comment;
    }
  }
  [[nodiscard]] bool opens_block(std::size_t i) const { return close_of_[i] != kNone; }
  [[nodiscard]] bool closes_block(std::size_t i) const { return open_of_[i] != kNone; }
  // Tracks nesting once token i is emitted.
  void note_code(std::size_t i) {
    const SourceToken& tok = t_[i];
    if (tok.kind == K::Punct && is(tok, "(")) ++paren_;
    if (tok.kind == K::Call) ++paren_;
    if (tok.kind == K::Punct && is(tok, ")") && paren_ > 0) --paren_;
    if (depth_ == 0 && paren_ == 0 && tok.kind == K::Keyword && starts_line(i)) item_ = tok.text;
    if (opens_block(i)) {
      Context c = Context::Other;
      if (depth_ == 0) {
        if (item_ == "rule") c = Context::Rule;
        else if (item_ == "heuristic") c = Context::Heuristic;
        else if (item_ == "graph") c = Context::Graph;
      }
      blocks_.push_back({one_line_[i] != 0, c});
      ++depth_;
    }
    statement_open_ = !(tok.kind == K::Punct && (is(tok, ";") || is(tok, "{") || is(tok, "}")));
  }

  [[nodiscard]] Context context() const { return blocks_.empty() ? Context::Other : blocks_.back().context; }

  // Token i starts a declaration or a statement of its block: it goes on a line of its own.
  [[nodiscard]] bool starts_line(std::size_t i) const {
    const SourceToken& tok = t_[i];
    if (paren_ > 0 || tok.kind != K::Keyword) return false;
    const std::string& w = tok.text;
    if (kind_ == SourceKind::Fas) {
      if (depth_ == 0)
        return w == "import" || w == "priorities" || w == "states" || w == "init" || w == "rule" || w == "goal" ||
               w == "heuristic";
      if (context() == Context::Rule)
        return w == "pre" || w == "precondition" || w == "delete" || w == "add" || w == "action" || w == "delay" ||
               w == "priority" || w == "unconditional";
      if (context() == Context::Heuristic)
        return w == "held" || w == "units" || w == "robots" || w == "fetch" || w == "op_time";
      return false;
    }
    if (depth_ == 0) return w == "graph";
    // In a graph: parts, node and op start statements; elsewhere the same words are names.
    return context() == Context::Graph && !statement_open_ && (w == "parts" || w == "node" || w == "op");
  }

  // A line broken inside a statement: indented two more.
  [[nodiscard]] bool continues(std::size_t i) const {
    if (closes_block(i) || is_comment(t_[i])) return false;
    if (paren_ > 0) return true;
    if (starts_line(i)) return false;
    if (kind_ == SourceKind::Aog) return depth_ > 0 ? statement_open_ : false;
    if (depth_ == 0) return true;  // `goal (A)` and its next line
    return context() == Context::Rule || context() == Context::Heuristic;
  }

  // No space between code tokens a and b.
  [[nodiscard]] bool glued(std::size_t a, std::size_t b) const {
    if (a == kNone) return false;
    const SourceToken &x = t_[a], &y = t_[b];
    if (x.kind == K::Call || (x.kind == K::Punct && is(x, "("))) return true;
    if (y.kind == K::Punct && (is(y, ")") || is(y, ",") || is(y, ";"))) return true;
    if (y.kind == K::Punct && is(y, ":")) return x.kind == K::Keyword || x.text.starts_with("?");
    if (x.kind == K::Punct && is(x, ":")) return a > 0 && t_[a - 1].text.starts_with("?");
    // A sign: glued to its operand, unless that would make a negative number of the two.
    if (x.kind == K::Punct && is(x, "-") && unary(a)) {
      char c = y.text.empty() ? ' ' : y.text[0];
      return !(c >= '0' && c <= '9') && c != '.';
    }
    return false;
  }
  [[nodiscard]] bool unary(std::size_t minus) const {
    std::size_t p = minus;
    while (p > 0 && is_comment(t_[p - 1])) --p;
    if (p == 0) return true;
    const SourceToken& b = t_[p - 1];
    if (b.kind == K::Call || b.kind == K::Keyword) return true;
    if (b.kind != K::Punct) return false;
    return !is(b, ")");
  }

  void flush() {
    while (!line_.empty() && line_.back() == ' ') line_.pop_back();
    if (!line_.empty()) out_ += std::string(indent_, ' ') + line_ + "\n";
    line_.clear();
    indent_ = 0;
  }

  std::vector<SourceToken> t_;
  SourceKind kind_;
  std::vector<std::size_t> close_of_, open_of_;
  std::vector<char> one_line_;  // per '{': its block stays on one line
  std::vector<Open> blocks_;
  std::size_t depth_ = 0, paren_ = 0, indent_ = 0;
  std::string item_;            // the keyword of the declaration at depth 0
  bool statement_open_ = false; // a graph statement has begun and not yet ended with ';'
  std::string line_, out_;
};

}  // namespace

std::string format_source(const std::string& text, SourceKind kind) {
  return Formatter(kind == SourceKind::Fas ? parse::lex_fas(text) : parse::lex_aog(text), kind).run();
}

bool same_tokens(const std::string& a, const std::string& b, SourceKind kind) {
  auto lex = [&](const std::string& t) { return kind == SourceKind::Fas ? parse::lex_fas(t) : parse::lex_aog(t); };
  std::vector<SourceToken> x = lex(a), y = lex(b);
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].kind != y[i].kind || x[i].text != y[i].text) return false;
  return true;
}

}  // namespace fas
