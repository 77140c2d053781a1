#include <doctest/doctest.h>

#include "test_support.h"

using fas::test::Compilation;
using fas::test::Files;

TEST_CASE("the flashlight graph of seed 001 checks: 4 parts, 7 subassemblies, 15 operations") {
  fas::CompiledRules rs = fas::test::compile_files({"examples/flashlight/flashlight.aog"});
  REQUIRE(rs.graphs.size() == 1);
  const auto& g = rs.graphs[0];
  CHECK(g.name == "Flashlight");
  CHECK(g.part_count == 4);
  CHECK(g.nodes.size() == 4 + 7 + 1);
  CHECK(g.ops.size() == 15);
  CHECK(g.node(g.root).parts.count() == 4);
  CHECK(g.node(g.root).made_by.size() == 4);
  const auto& h7 = g.ops[6];
  CHECK(h7.name == "h7");
  CHECK(h7.kind == "insert");
  CHECK(h7.weight == 2);
  CHECK(h7.time.mean() == 2);
  CHECK(g.node(h7.parent).name == "CRS");
}

TEST_CASE("ops with more than two children are valid when they partition the parent") {
  Compilation c(Files{{"hinge.aog", "graph Hinge { parts { Leaf1 Leaf2 Pin } op join insert Hinge <- Leaf1 Leaf2 Pin time gauss(3, 0.5); }"}});
  REQUIRE(c.kinds().empty());
  CHECK(c.result.checked->graphs[0].ops[0].children.size() == 3);
}

TEST_CASE("every problem in a graph is reported, not just the first") {
  Compilation c(Files{{"g.aog", R"(graph G {
    parts { A B C A }
    node AB { A B }
    node X { A Q }
    op o1 x AB <- A B weight -1;
    op o2 x G <- AB;
    op o3 x G <- AB C time triangular(3, 1, 2);
  })"}});
  auto k = c.kinds();
  CHECK(k == std::vector<std::string>{"duplicate-name", "unknown-name", "invalid-weight",
                                      "op-too-few-children", "invalid-distribution"});
  CHECK_FALSE(c.result.checked);
}

TEST_CASE("a graph whose subassembly cannot be made warns but checks") {
  Compilation c(Files{{"g.aog", "graph G { parts { A B C } node AB { A B } op o x G <- AB C; }"}});
  CHECK(c.kinds() == std::vector<std::string>{"root-unsolvable", "node-unmade"});
  CHECK(c.result.checked);
}
