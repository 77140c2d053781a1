#include <doctest/doctest.h>

#include "ast/ast_dump.h"
#include "parse/parse.h"

using namespace fas;

namespace {
struct Parsed {
  SourceManager sources;
  Diagnostics diags;
  ast::FasFile file;
  explicit Parsed(const std::string& text) {
    SourceId id = sources.add("t.fas", text);
    file = parse_fas(sources, id, diags);
  }
};
}  // namespace

TEST_CASE("Table 1 of seed 000 parses with its section labels") {
  Parsed p(R"(rule op1 {
    Precondition: (Robot ?rid Ready)
  })");
  // Section keywords are lower case; `Precondition:` is a syntax error with a clear message.
  CHECK(p.diags.has_errors());
  Parsed q(R"(rule op1 {
    precondition: (Robot ?rid Ready) (Robot ?rid Hand Empty)
    delete: (Robot ?rid Ready)
    add: (Robot ?rid Ready)
    action: (Robot ?rid do_op1)
    delay: (Time Robot ?rid do_op1)
    priority: 5
    unconditional: NULL
  })");
  REQUIRE_FALSE(q.diags.has_errors());
  REQUIRE(q.file.rules.size() == 1);
  const ast::Rule& r = q.file.rules[0];
  CHECK(r.pre.size() == 2);
  CHECK(r.deletes.size() == 1);
  CHECK(r.delay.kind == ast::DelaySpec::Kind::Lookup);
  CHECK(r.delay.lookup_head == "Time");
  CHECK(r.priority == 5);
  CHECK_FALSE(r.unconditional);
}

TEST_CASE("a minus glued to a digit is a sign; a spaced one subtracts") {
  Parsed p("init { (Count arrivals -1) }\nrule r { pre (Count ?a ?k) add (Count ?a ?k - 1) (Count ?a ?k -1) }");
  REQUIRE_FALSE(p.diags.has_errors());
  CHECK(p.file.init[0].fields.size() == 3);
  CHECK(p.file.rules[0].adds[0].fields.size() == 3);
  CHECK(ast::expr_text(p.file, p.file.rules[0].adds[0].fields[2]) == "(?k - 1)");
  CHECK(p.file.rules[0].adds[1].fields.size() == 4);
}

TEST_CASE("a call is a name glued to its parenthesis; a spaced one is two fields") {
  Parsed p("rule r { pre (A ?x) add (B ?x (1 + 2)) delay uniform(1, 2) }");
  REQUIRE_FALSE(p.diags.has_errors());
  CHECK(p.file.rules[0].adds[0].fields.size() == 3);
  const ast::Expr& d = p.file.expr(p.file.rules[0].delay.value);
  CHECK(d.kind == ast::ExprKind::Call);
  CHECK(d.name() == "uniform");
  CHECK(d.args.size() == 2);
}

TEST_CASE("operators have the usual precedence") {
  Parsed p("rule r { pre (A ?x) ?x * 2 + 1 > -?x add (A ?x + 2 * 3 % 4) }");
  REQUIRE_FALSE(p.diags.has_errors());
  const ast::Condition& t = p.file.rules[0].pre[1];
  CHECK(ast::expr_text(p.file, t.lhs) == "((?x * 2) + 1)");
  CHECK(ast::expr_text(p.file, t.rhs) == "-?x");
  CHECK(ast::expr_text(p.file, p.file.rules[0].adds[0].fields[1]) == "(?x + ((2 * 3) % 4))");
}

TEST_CASE("keywords are plain symbols inside facts and lookups") {
  Parsed p("states { (Mode add delete) } init { (Mode add delete) } rule r { pre (Mode add ?x) delay (Time not) }");
  REQUIRE_FALSE(p.diags.has_errors());
  CHECK(p.file.shapes[0].fields[1].constant.text == "add");
  CHECK(p.file.rules[0].delay.lookup_head == "Time");
}

TEST_CASE("syntax errors are collected with readable messages, and the tree is dropped") {
  Parsed p("rule r { pre (A ?x) priority }\nrule s { pre (A ?x) ) }");
  REQUIRE(p.diags.error_count() >= 2);
  auto all = p.diags.sorted();
  CHECK(all[0].kind == DiagKind::SyntaxError);
  CHECK(all[0].loc.line == 1);
  CHECK(all[0].message.find("unexpected '}'") == 0);
  CHECK(all[1].loc.line == 2);
  CHECK(p.file.rules.empty());
}

TEST_CASE("strings unescape, and an unterminated one is an invalid token") {
  Parsed p(R"(init { (Log "a \"quoted\" word\n") })");
  REQUIRE_FALSE(p.diags.has_errors());
  CHECK(p.file.expr(p.file.init[0].fields[1]).lit.text == "a \"quoted\" word\n");
  Parsed q("init { (Log \"open) }");
  REQUIRE(q.diags.has_errors());
  CHECK(q.diags.sorted()[0].kind == DiagKind::InvalidToken);
  CHECK(q.diags.sorted()[0].message.find("unterminated string") == 0);
}

TEST_CASE("an .aog file parses to parts, nodes and ops with weights and times") {
  SourceManager sources;
  Diagnostics diags;
  SourceId id = sources.add("g.aog", R"(graph P { parts { A B time } node AB { A B }
    op o1 screw AB <- A B weight 3 time uniform(1, 2);
    op o2 place P <- AB time weight 0 time 2.5; })");
  ast::AogFile g = parse_aog(sources, id, diags);
  REQUIRE_FALSE(diags.has_errors());
  CHECK(g.graph.text == "P");
  CHECK(g.parts.size() == 3);  // `time` is a keyword, and a part's name too
  REQUIRE(g.ops.size() == 2);
  CHECK(g.ops[0].weight->i == 3);
  CHECK(g.ops[0].time->function == "uniform");
  CHECK(g.ops[1].children.size() == 2);
  CHECK(g.ops[1].children[1].text == "time");
  CHECK(g.ops[1].time->args[0].d == 2.5);
}
