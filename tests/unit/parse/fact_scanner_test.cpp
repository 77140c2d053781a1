// The fast path for fact files against the full grammar: where it takes a file it must build
// the grammar's tree, locations included; anything else it must leave to the grammar.
#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "parse/fact_scanner.h"
#include "parse/parse.h"

using namespace fas;

namespace {

std::string loc_text(const Loc& l) { return fmt::format("{}:{}+{}", l.line, l.col, l.len); }

// The init facts of a tree, one line a fact, every field with its kind, value and place.
std::string facts_text(const ast::FasFile& f) {
  std::string out;
  for (const ast::Tuple& t : f.init) {
    out += "(" + loc_text(t.loc);
    for (ast::ExprId id : t.fields) {
      const ast::Expr& e = f.expr(id);
      out += fmt::format(" [{} {} {} {} {:.17g} {}]", static_cast<int>(e.kind), static_cast<int>(e.lit.kind),
                         e.lit.text, e.lit.i, e.lit.d, loc_text(e.loc));
    }
    out += ")\n";
  }
  return out;
}

// The literals scan_fact_literals hands over, one line a fact, as facts_text prints a tree's.
struct LiteralsText final : parse::FactVisitor {
  std::string out;
  void reserve(std::size_t, std::size_t) override {}
  bool fact(std::span<const ast::Literal> fields) override {
    out += "(";
    for (const ast::Literal& l : fields)
      out += fmt::format(" [{} {} {} {} {:.17g}]", static_cast<int>(ast::ExprKind::Literal), static_cast<int>(l.kind),
                         l.text, l.i, l.d);
    out += ")\n";
    return true;
  }
};

std::string tree_literals_text(const ast::FasFile& f) {
  std::string out;
  for (const ast::Tuple& t : f.init) {
    out += "(";
    for (ast::ExprId id : t.fields) {
      const ast::Literal& l = f.expr(id).lit;
      out += fmt::format(" [{} {} {} {} {:.17g}]", static_cast<int>(f.expr(id).kind), static_cast<int>(l.kind), l.text,
                         l.i, l.d);
    }
    out += ")\n";
  }
  return out;
}

struct Both {
  SourceManager sources;
  Diagnostics diags;
  std::optional<ast::FasFile> fast;
  ast::FasFile full;
  bool literals_taken = false;
  std::string literals;
  explicit Both(const std::string& text) {
    SourceId id = sources.add("t.fas", text);
    fast = parse::scan_fact_file(sources.get(id), id);
    full = parse_fas_with_grammar(sources, id, diags);
    LiteralsText v;
    literals_taken = parse::scan_fact_literals(sources.get(id), v);
    literals = v.out;
  }
};

void check_taken(const std::string& text) {
  CAPTURE(text);
  Both b(text);
  REQUIRE(b.fast.has_value());
  REQUIRE_FALSE(b.diags.has_errors());
  CHECK(facts_text(*b.fast) == facts_text(b.full));
  CHECK(b.fast->rules.empty());
  // Without the tree: the same literals, fact by fact.
  CHECK(b.literals_taken);
  CHECK(b.literals == tree_literals_text(b.full));
}

// `literals`: whether scan_fact_literals takes it (it reports no column, so it takes a file with
// bytes outside ASCII, and must then agree with the grammar).
void check_declined(const std::string& text, bool literals = false) {
  CAPTURE(text);
  Both b(text);
  CHECK_FALSE(b.fast.has_value());
  CHECK(b.literals_taken == literals);
  if (literals) {
    REQUIRE_FALSE(b.diags.has_errors());
    CHECK(b.literals == tree_literals_text(b.full));
  }
}

}  // namespace

TEST_CASE("the fact scanner builds the grammar's tree for fact files") {
  check_taken("");
  check_taken("// only a comment\n");
  check_taken("init { }");
  check_taken("init {\n  (robot 1 ready)\n  (site 1 4 base 1)\n}\n");
  check_taken("init{(a)(b 2)}init {(c -3 4.5 \"s\")}");
  check_taken("/* block\n comment */ init { (x 1e5 1.5e3 1.5e 2.5E-2 7) }");
  check_taken("init { (Robot add rule init not NULL) }");  // keywords are symbols inside a fact
  check_taken("init { (multi\n   line\n tuple) (s \"a\\\"b\\\\c\\n\\t\") }");
  check_taken("init {\r\n\t(tabs\tand\r\n crlf) // trailing\r\n}");
  check_taken("init { (-0 -12 0012 9223372036854775807 -9223372036854775808) }");
  check_taken("init { (_under _1 a_b) () }");
}

TEST_CASE("the fact scanner leaves everything else to the grammar") {
  check_declined("rule r { pre (a) add (b) }");
  check_declined("import \"x.fas\";\ninit { (a) }");
  check_declined("states { (a ?x) }");
  check_declined("init { (a ?x) }");
  check_declined("init { (a (b)) }");
  check_declined("init { (a f(1)) }");
  check_declined("init { (a - 1) }");
  check_declined("init { (a 1 + 2) }");
  check_declined("init { (a 9223372036854775808) }");  // out of range: the grammar's diagnostic
  check_declined("init { (a \"bad \\q escape\") }");
  check_declined("init { (a \"unterminated) }");
  check_declined("init { (a) ");
  check_declined("init { (a ");
  check_declined("init (a)");
  check_declined("initial { (a) }");
  check_declined("/* unterminated comment init { (a) }");
  check_declined("init { (caf\xc3\xa9 1) }");  // columns after it are code points in the grammar
  check_declined("// \xc3\xa9\ninit { (a) }", true);
  check_declined("init { (s \"caf\xc3\xa9\") (t 2) }", true);
  check_declined("init { (a) } goal (a)");
}

TEST_CASE("random fact files: the scanner takes them all and agrees with the grammar") {
  std::mt19937 rng(6);
  const std::vector<std::string> words = {"a", "Robot", "init", "not", "x_1", "_", "-7", "0", "42", "3.25",
                                          "1e5", "2.5e-3", "\"s\"", "\"\\\"q\\\"\"", "\"\""};
  const std::vector<std::string> gaps = {" ", "  ", "\n", "\t", " // c\n", " /* c */ ", "\r\n"};
  for (int round = 0; round < 200; ++round) {
    std::string text;
    int blocks = 1 + static_cast<int>(rng() % 3);
    for (int b = 0; b < blocks; ++b) {
      text += "init {" + gaps[rng() % gaps.size()];
      int facts = static_cast<int>(rng() % 6);
      for (int f = 0; f < facts; ++f) {
        text += "(";
        int fields = static_cast<int>(rng() % 5);
        for (int i = 0; i < fields; ++i) {
          if (i > 0) text += gaps[rng() % gaps.size()];
          text += words[rng() % words.size()];
        }
        text += ")" + gaps[rng() % gaps.size()];
      }
      text += "}" + gaps[rng() % gaps.size()];
    }
    check_taken(text);
  }
}
