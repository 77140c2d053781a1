#include <doctest/doctest.h>

#include "detail/network_dump.h"
#include "test_support.h"

using namespace fas;

namespace {
const char* kStates = "states { (A ?x ?y) (B ?x ?y) (C ?x) }\n";
std::size_t count(const CompiledRules& rs, NodeKind k) {
  std::size_t n = 0;
  for (const BetaNode& b : rs.nodes) n += b.kind == k;
  return n;
}
}  // namespace

TEST_CASE("patterns with the same arity and constants share one alpha memory") {
  auto rs = test::compile_text(std::string(kStates) +
                               "rule r1 { pre (A 1 ?x) (B ?x ?y) }\nrule r2 { pre (B ?p ?q) (A 1 ?z) }");
  REQUIRE(rs);
  CHECK(rs->alphas.size() == 2);  // (A 1 _) and (B _ _)
}

TEST_CASE("rules that begin with the same conditions share their join nodes") {
  auto rs = test::compile_text(std::string(kStates) +
                               "rule r1 { pre (A ?x ?y) (B ?y ?z) (C ?z) }\n"
                               "rule r2 { pre (A ?p ?q) (B ?q ?r) not (C ?r) }\n"
                               "rule r3 { pre (A ?x ?y) (C ?y) }");
  REQUIRE(rs);
  // r1 and r2 share (A) and (A)(B) (variable names do not matter, positions do); r3 shares (A).
  CHECK(count(*rs, NodeKind::Join) == 4);  // A, A-B, A-B-C, A-C
  CHECK(count(*rs, NodeKind::Negative) == 1);
  CHECK(count(*rs, NodeKind::Terminal) == 3);
}

TEST_CASE("a repeated variable is a test inside a pattern or a hash-indexed join across patterns") {
  auto rs = test::compile_text(std::string(kStates) + "rule r { pre (A ?x ?x) (B ?x ?y) ?y != 3 }");
  REQUIRE(rs);
  REQUIRE(rs->alphas.size() == 2);
  CHECK(rs->alphas[0].sames.size() == 1);
  const BetaNode& join = rs->nodes[2];
  REQUIRE(join.kind == NodeKind::Join);
  REQUIRE(join.tests.size() == 1);
  CHECK(join.tests[0].left == Slot{0, 1});
  CHECK(join.tests[0].right_field == 1);
  REQUIRE(join.filters.size() == 1);  // placed where ?y is bound
  CHECK(expr_text(rs->exprs, rs->symbols, join.filters[0]) == "(L1[2] != 3)");
}

TEST_CASE("alpha successors are ordered deepest first") {
  auto rs = test::compile_text(std::string(kStates) + "rule r { pre (C ?x) (C ?y) (C ?z) }");
  REQUIRE(rs);
  REQUIRE(rs->alphas.size() == 1);
  const auto& s = rs->alphas[0].successors;
  REQUIRE(s.size() == 3);
  CHECK(rs->node(s[0]).level == 3);
  CHECK(rs->node(s[2]).level == 1);
}

TEST_CASE("a comparison of constants is decided at compile time") {
  auto rs = test::compile_text(std::string(kStates) + "rule yes { pre (C ?x) 1 < 2 }\nrule no { pre (C ?x) 2 < 1 }");
  REQUIRE(rs);
  CHECK(rs->rules[0].terminal.valid());
  CHECK(rs->nodes[rs->rules[0].terminal.index()].parent.valid());
  CHECK_FALSE(rs->rules[1].terminal.valid());  // it can never fire: no terminal
}

TEST_CASE("the Graphviz form names every alpha memory and node and links each to its parent") {
  auto rs = test::compile_text(std::string(kStates) + "rule r { pre (A ?x ?y) not (C ?y) }");
  REQUIRE(rs);
  std::string dot = network_dot(*rs);
  CHECK(dot.starts_with("digraph rete {"));
  for (std::size_t i = 0; i < rs->alphas.size(); ++i) CHECK(dot.find(fmt::format("a{} [", i)) != std::string::npos);
  for (std::size_t i = 1; i < rs->nodes.size(); ++i)
    CHECK(dot.find(fmt::format("n{} -> n{};", rs->nodes[i].parent.value, i)) != std::string::npos);
  CHECK(dot.find("invtrapezium") != std::string::npos);  // the `not`
}
