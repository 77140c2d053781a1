#include <doctest/doctest.h>

#include <bit>
#include <random>
#include <set>

#include <fmt/format.h>

#include "detail/tree_times.h"

#include "detail/solution_trees.h"
#include "test_support.h"

using namespace fas;
using namespace fas::andor;

namespace {

const Graph& graph_of(test::Compilation& c) {
  INFO(c.rendered());
  REQUIRE(c.result.checked);
  REQUIRE(c.result.checked->graphs.size() == 1);
  return c.result.checked->graphs[0];
}

// A solution tree of the root is a set of ops with one op making the root, one op making each
// non-part child of an op in the set, and nothing else: checked on every subset of ops.
std::uint64_t brute_force_count(const Graph& g) {
  std::size_t n = g.ops.size();
  std::uint64_t count = 0;
  for (std::uint64_t mask = 1; mask < (std::uint64_t{1} << n); ++mask) {
    std::vector<int> makers(g.nodes.size(), 0);
    for (std::size_t o = 0; o < n; ++o)
      if (mask >> o & 1) ++makers[g.ops[o].parent.index()];
    bool ok = makers[g.root.index()] == 1;
    std::vector<bool> needed(g.nodes.size(), false);
    needed[g.root.index()] = true;
    for (std::size_t o = 0; o < n && ok; ++o)
      if (mask >> o & 1)
        for (andor::NodeId c : g.ops[o].children) needed[c.index()] = true;
    for (std::size_t i = 0; i < g.nodes.size() && ok; ++i) {
      if (g.nodes[i].is_part) continue;
      if (needed[i] && makers[i] != 1) ok = false;
      if (!needed[i] && makers[i] != 0) ok = false;
    }
    count += ok;
  }
  return count;
}

// A random graph: random subassemblies of up to `parts` parts, each op splitting a node into
// 2 or 3 declared pieces, at most `max_ops` ops.
std::string random_graph(std::mt19937& rng, int parts, int max_ops, bool times = false) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  unsigned all = (1u << parts) - 1;
  std::set<unsigned> have;
  for (int i = 0; i < parts; ++i) have.insert(1u << i);
  have.insert(all);
  for (int k = 0; k < parts * 2; ++k) {
    unsigned s = static_cast<unsigned>(rng()) & all;
    if (std::popcount(s) >= 2 && s != all) have.insert(s);
  }
  auto name = [&](unsigned s) {
    if (s == all) return std::string("G");
    if (std::popcount(s) == 1) return fmt::format("p{}", std::countr_zero(s));
    return fmt::format("n{}", s);
  };
  std::string out = "graph G {\n  parts {";
  for (int i = 0; i < parts; ++i) out += fmt::format(" p{}", i);
  out += " }\n";
  for (unsigned s : have)
    if (s != all && std::popcount(s) >= 2) {
      out += fmt::format("  node {} {{", name(s));
      for (int i = 0; i < parts; ++i)
        if (s >> i & 1) out += fmt::format(" p{}", i);
      out += " }\n";
    }
  int ops = 0;
  std::vector<unsigned> list(have.begin(), have.end());
  std::set<std::vector<unsigned>> made;
  for (int tries = 0; tries < 400 && ops < max_ops; ++tries) {
    unsigned parent = list[static_cast<std::size_t>(pick(static_cast<int>(list.size())))];
    if (std::popcount(parent) < 2) continue;
    // Split the parent into pieces that are all declared assemblies.
    unsigned a = list[static_cast<std::size_t>(pick(static_cast<int>(list.size())))];
    if ((a & parent) != a || a == parent || a == 0) continue;
    unsigned rest = parent & ~a;
    std::vector<unsigned> pieces{a};
    if (have.count(rest)) {
      pieces.push_back(rest);
    } else {
      unsigned b = list[static_cast<std::size_t>(pick(static_cast<int>(list.size())))];
      if ((b & rest) != b || b == rest || b == 0 || !have.count(rest & ~b)) continue;
      pieces.push_back(b);
      pieces.push_back(rest & ~b);
    }
    std::vector<unsigned> key = pieces;
    std::sort(key.begin(), key.end());
    key.push_back(parent);
    if (!made.insert(key).second) continue;
    out += fmt::format("  op o{} x {} <-", ops, name(parent));
    for (unsigned p : pieces) out += " " + name(p);
    out += fmt::format(" weight {}", 1 + pick(9));
    if (times) out += fmt::format(" time {}.{}", pick(5), pick(10));  // decimal times, 0 among them
    out += ";\n";
    ++ops;
  }
  return out + "}\n";
}

}  // namespace

TEST_CASE("seed 001's flashlight: 8 trees, best cost 11 twice, the rest 13 13 13 13 14 14, 10 sequences") {
  CompiledRules rs = test::compile_files({"examples/flashlight/flashlight.aog"});
  REQUIRE(rs.graphs.size() == 1);
  const Graph& g = rs.graphs[0];
  CHECK(count_solution_trees(g, g.root) == 8);
  auto trees = list_solution_trees(g, g.root, 100);
  std::multiset<std::int64_t> costs;
  std::size_t sequences = 0;
  for (const auto& t : trees) {
    costs.insert(t.cost);
    sequences += assembly_sequences(g, t, 100).size();
  }
  CHECK(costs == std::multiset<std::int64_t>{11, 11, 13, 13, 13, 13, 14, 14});
  CHECK(sequences == 10);
  AoStarResult best = best_solution_trees(g, g.root, 100);
  REQUIRE(best.cost);
  CHECK(*best.cost == 11);
  CHECK(best.best.size() == 2);
  CHECK(best.expansions < g.nodes.size());  // AO* did not need the whole graph

  // A fixed sequence (A-B-C of figure 2) and a precedence diagram (figure 3's first).
  std::vector<std::string> unknown;
  CHECK(count_solution_trees(g, g.root, only_ops(g, {"h13", "h7", "h4"}, unknown)) == 1);
  CHECK(count_solution_trees(g, g.root, only_ops(g, {"h13", "h7", "h11", "h5", "h4"}, unknown)) == 2);
  CHECK(unknown.empty());
  only_ops(g, {"h99"}, unknown);
  CHECK(unknown == std::vector<std::string>{"h99"});
}

TEST_CASE("tree counts equal brute-force enumeration on seeded random graphs of up to 10 parts") {
  int nontrivial = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    int parts = 2 + static_cast<int>(seed % 9);  // 2..10
    std::string text = random_graph(rng, parts, 16);
    test::Compilation c(test::Files{{"g.aog", text}});
    INFO("seed " << seed << "\n" << text);
    const Graph& g = graph_of(c);
    std::uint64_t brute = brute_force_count(g);
    CHECK(count_solution_trees(g, g.root) == brute);
    auto trees = list_solution_trees(g, g.root, 1u << 20);
    CHECK(trees.size() == brute);
    AoStarResult best = best_solution_trees(g, g.root, 1u << 20);
    if (brute == 0) {
      CHECK_FALSE(best.cost);
      continue;
    }
    ++nontrivial;
    std::int64_t least = trees[0].cost;
    for (const auto& t : trees) least = std::min(least, t.cost);
    REQUIRE(best.cost);
    CHECK(*best.cost == least);
    std::size_t ties = 0;
    for (const auto& t : trees) ties += t.cost == least;
    CHECK(best.best.size() == ties);
  }
  CHECK(nontrivial > 30);
}

TEST_CASE("counts beyond 64 bits are exact") {
  // A chain of 70 parts, each step made by either of two ops: 2^69 solution trees.
  std::string text = "graph C {\n  parts {";
  for (int i = 1; i <= 70; ++i) text += fmt::format(" p{}", i);
  text += " }\n";
  for (int k = 2; k < 70; ++k) {
    text += fmt::format("  node n{} {{", k);
    for (int i = 1; i <= k; ++i) text += fmt::format(" p{}", i);
    text += " }\n";
  }
  for (int k = 2; k <= 70; ++k) {
    std::string parent = k == 70 ? "C" : fmt::format("n{}", k);
    std::string left = k == 2 ? "p1" : fmt::format("n{}", k - 1);
    text += fmt::format("  op a{} x {} <- {} p{};\n  op b{} x {} <- {} p{};\n", k, parent, left, k, k, parent, left, k);
  }
  text += "}\n";
  test::Compilation c(test::Files{{"c.aog", text}});
  const Graph& g = graph_of(c);
  CHECK(count_solution_trees(g, g.root).str() == "590295810358705651712");  // 2^69
}

TEST_CASE("trees by time: the flashlight's least total time is 9 (4 trees), its least critical path 8 (2 trees)") {
  CompiledRules rs = test::compile_files({"examples/flashlight/flashlight.aog"});
  const Graph& g = rs.graphs[0];
  TimedTrees total = best_trees_by_time(g, g.root, TreeTime::Total, 100);
  REQUIRE(total.best);
  CHECK(total.best->text() == "9");
  CHECK(total.trees.size() == 4);
  TimedTrees path = best_trees_by_time(g, g.root, TreeTime::Path, 100);
  REQUIRE(path.best);
  CHECK(path.best->text() == "8");
  REQUIRE(path.trees.size() == 2);
  // h13 (Cap + Receptacle, 4) and h15 (Stick + Handle, 1) at once, then h2 (4): 8, against a total of 9.
  std::string names;
  for (OpId o : path.trees[0].ops) names += g.op(o).name + " ";
  CHECK(names == "h2 h13 h15 ");
  CHECK(tree_time(g, path.trees[0], TreeTime::Total).text() == "9");
}

TEST_CASE("trees by time equal brute force over every tree on seeded random graphs with decimal times") {
  int nontrivial = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed * 7919);
    int parts = 2 + static_cast<int>(seed % 9);
    std::string text = random_graph(rng, parts, 16, true);
    test::Compilation c(test::Files{{"g.aog", text}});
    INFO("seed " << seed << "\n" << text);
    const Graph& g = graph_of(c);
    auto trees = list_solution_trees(g, g.root, 1u << 20);
    for (TreeTime by : {TreeTime::Total, TreeTime::Path}) {
      TimedTrees best = best_trees_by_time(g, g.root, by, 1u << 20);
      if (trees.empty()) {
        CHECK_FALSE(best.best);
        continue;
      }
      ++nontrivial;
      Time least = Time::infinity();
      for (const auto& t : trees) least = std::min(least, tree_time(g, t, by));
      REQUIRE(best.best);
      CHECK(*best.best == least);
      std::set<std::vector<OpId>> want, got;
      for (const auto& t : trees)
        if (tree_time(g, t, by) == least) want.insert(t.ops);
      for (const auto& t : best.trees) {
        CHECK(tree_time(g, t, by) == least);
        got.insert(t.ops);
      }
      CHECK(got == want);
      CHECK(best.trees.size() == want.size());  // each once
    }
  }
  CHECK(nontrivial > 60);
}
