// Seeded random cells for the search's tests (robots and jobs; assembly cells on random line
// graphs) and an independent reference: uniform-cost search over environments kept as values.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "compile_rule_set.h"
#include "detail/search.h"
#include "engine/firing.h"
#include "match/naive_matcher.h"
#include "test_support.h"

namespace fas::test {


// Robots with their own speed per job kind, jobs with durations and precedences: the optimal
// schedule is an unrelated-machines problem that a greedy agenda order does not solve. With
// `decimals`, job durations have that many decimals (1.4, 2.35), whose sums floating point misses.
// `identical`: every robot has the same speeds (interchangeable robots, search/symmetry.h).
inline std::string random_cell(std::mt19937& rng, int decimals = 0, bool identical = false) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  int robots = 1 + pick(3), jobs = 2 + pick(3);
  if (identical) robots = 2 + pick(3);
  int speeds[2] = {1 + pick(3), 1 + pick(3)};
  std::string out = R"(states { (Robot ?r Ready) (Job ?j ?kind ?d:num) (Speed ?r ?kind ?s:int)
  (After ?j ?before) (Done ?j) (Started ?j) }
init {)";
  for (int r = 0; r < robots; ++r) {
    out += fmt::format(" (Robot r{} Ready)", r);
    for (int k = 0; k < 2; ++k) out += fmt::format(" (Speed r{} k{} {})", r, k, identical ? speeds[k] : 1 + pick(3));
  }
  for (int j = 0; j < jobs; ++j) {
    if (decimals == 0) out += fmt::format(" (Job j{} k{} {})", j, pick(2), 1 + pick(4));
    else out += fmt::format(" (Job j{} k{} {:.{}f})", j, pick(2), (1 + pick(400)) / 100.0, decimals);
    if (j > 0 && pick(3) == 0) out += fmt::format(" (After j{} j{})", j, pick(j));
  }
  out += R"( }
rule start {
  pre (Robot ?r Ready) (Job ?j ?k ?d) (Speed ?r ?k ?s)
      not { (After ?j ?b) ?b != none } 
  delete (Robot ?r Ready) (Job ?j ?k ?d)
  add (Robot ?r Ready) (Done ?j)
  action (Do ?r ?j)
  delay ?d * ?s
  priority 2
}
rule release {
  pre ?a <- (After ?j ?b) (Done ?b)
  delete ?a
  priority 3
}
goal)";
  for (int j = 0; j < jobs; ++j) out += fmt::format(" (Done j{})", j);
  return out + "\n";
}

// A product of n parts in a line (x0 ... x{n-1}): every run of two or more parts is a node, and
// each way of cutting a run in two is an op, with a random time.
inline std::string random_line_graph(std::mt19937& rng, const std::string& name, int n) {
  auto run = [&](int a, int b) {  // parts a..b-1
    if (b - a == 1) return fmt::format("{}x{}", name, a);
    if (a == 0 && b == n) return name;
    return fmt::format("{}n{}_{}", name, a, b);
  };
  std::string out = fmt::format("graph {} {{\n  parts {{", name);
  for (int i = 0; i < n; ++i) out += " " + run(i, i + 1);
  out += " }\n";
  for (int len = 2; len < n; ++len)
    for (int a = 0; a + len <= n; ++a) {
      out += fmt::format("  node {} {{", run(a, a + len));
      for (int i = a; i < a + len; ++i) out += " " + run(i, i + 1);
      out += " }\n";
    }
  int op = 0;
  for (int len = 2; len <= n; ++len)
    for (int a = 0; a + len <= n; ++a)
      for (int cut = a + 1; cut < a + len; ++cut)
        out += fmt::format("  op {}o{} join {} <- {} {} time {};\n", name, op++, run(a, a + len), run(a, cut),
                           run(cut, a + len), 1 + rng() % 2);
  return out + "}\n";
}

// The two-robot cell's own rules (examples/two-robot-cell/cell.fas) on one or two random
// products, a random arrival order, and a rule that makes the estimate inconsistent (but still
// admissible): a robot may put a part back into the buffer.
inline test::Files random_assembly_cell(std::mt19937& rng) {
  std::ifstream in(std::filesystem::path(FASC_SOURCE_DIR) / "examples/two-robot-cell/cell.fas");
  std::stringstream cell;
  cell << in.rdbuf();
  test::Files files{{"cell.fas", cell.str()}};
  int products = 1 + static_cast<int>(rng() % 2);
  std::vector<std::pair<std::string, std::string>> parts;  // unit, part
  std::string main = "import \"cell.fas\";\n", units;
  for (int p = 0; p < products; ++p) {
    std::string name = fmt::format("P{}", p);
    int n = products == 1 ? 2 + static_cast<int>(rng() % 3) : 2;
    files[name + ".aog"] = random_line_graph(rng, name, n);
    main += fmt::format("import \"{}.aog\";\n", name);
    for (int i = 0; i < n; ++i) parts.emplace_back("u" + name, fmt::format("{}x{}", name, i));
    units += fmt::format(" (Unit u{0} {0}) (Open u{0})", name);
  }
  std::shuffle(parts.begin(), parts.end(), rng);
  main += "init {" + units;
  for (std::size_t i = 0; i < parts.size(); ++i) main += fmt::format(" (Arrival {} {} {})", i + 1, parts[i].first, parts[i].second);
  main += R"( }
rule put_back {
  pre (Ready ?r) (Has ?r ?u ?p) (Part ?_ ?p) (BufferSpace ?b) ?b > 0 (Sites ?r ?k)
  delete (Ready ?r) (Has ?r ?u ?p) (Sites ?r ?k) (BufferSpace ?b)
  add (Ready ?r) (Buffered ?u ?p) (Sites ?r ?k + 1) (BufferSpace ?b - 1)
  delay 1
}
)";
  files["main.fas"] = main;  // the goal is the cell's: every unit finished
  return files;
}

inline bool less_values(const std::vector<Value>& a, const std::vector<Value>& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](const Value& x, const Value& y) {
    if (x.kind() != y.kind()) return x.kind() < y.kind();
    return x.as_int() < y.as_int();
  });
}

inline bool less_entries(const std::pair<Time, std::vector<Value>>& a, const std::pair<Time, std::vector<Value>>& b) {
  if (a.first != b.first) return a.first < b.first;
  return less_values(a.second, b.second);
}

// Uniform-cost search over environments kept as values: facts, delayed entries and time.
struct UcsState {
  std::set<std::vector<Value>, bool (*)(const std::vector<Value>&, const std::vector<Value>&)> facts{less_values};
  std::multiset<std::pair<Time, std::vector<Value>>, bool (*)(const std::pair<Time, std::vector<Value>>&, const std::pair<Time, std::vector<Value>>&)> delayed{less_entries};
  Time time;
  bool operator<(const UcsState& o) const {
    if (time != o.time) return time < o.time;
    if (facts.size() != o.facts.size()) return facts.size() < o.facts.size();
    if (delayed.size() != o.delayed.size()) return delayed.size() < o.delayed.size();
    auto fa = facts.begin(), fb = o.facts.begin();
    for (; fa != facts.end(); ++fa, ++fb) {
      if (less_values(*fa, *fb)) return true;
      if (less_values(*fb, *fa)) return false;
    }
    auto da = delayed.begin(), db = o.delayed.begin();
    for (; da != delayed.end(); ++da, ++db) {
      if (less_entries(*da, *db)) return true;
      if (less_entries(*db, *da)) return false;
    }
    return false;
  }
};

// The least makespan, or nothing when no schedule reaches the goal; -1 when more than
// `max_states` states would be needed to tell.
inline std::optional<Time> uniform_cost(const CompiledRules& rs, std::size_t max_states = SIZE_MAX) {
  NaiveMatcher naive(rs);
  auto load = [&](const UcsState& s, WorkingMemory& wm) {
    for (const auto& f : s.facts) wm.insert(f);
  };
  UcsState root;
  for (std::span<const Value> f : rs.init) root.facts.emplace(f.begin(), f.end());
  auto cmp = [](const UcsState& a, const UcsState& b) { return b.time < a.time; };
  std::priority_queue<UcsState, std::vector<UcsState>, decltype(cmp)> open(cmp);
  // A state's time is part of it, so the first path to a state is as cheap as any: states are
  // kept once, when first generated.
  std::set<UcsState> seen;
  auto push = [&](UcsState&& c) {
    if (seen.insert(c).second) open.push(std::move(c));
  };
  push(UcsState(root));
  while (!open.empty()) {
    UcsState s = open.top();
    open.pop();
    WorkingMemory wm;
    load(s, wm);
    if (naive.goal_matches(wm) > 0) return s.time;
    if (seen.size() > max_states) return Time::ticks(-1);
    auto acts = naive.activations(wm);
    for (const Activation& a : acts) {
      EvaluatedFiring e;
      evaluate_firing(rs, wm, a, e);
      UcsState c = s;
      for (FactId d : e.deletes) {
        auto fields = wm.fields(d);
        c.facts.erase(std::vector<Value>(fields.begin(), fields.end()));
      }
      for (std::span<const Value> added : e.adds) {
        std::vector<Value> f(added.begin(), added.end());
        if (e.delay == Time()) c.facts.insert(f);
        else c.delayed.insert({s.time + e.delay, f});
      }
      push(std::move(c));
    }
    if (acts.empty() && !s.delayed.empty()) {
      UcsState c = s;
      c.time = c.delayed.begin()->first;
      while (!c.delayed.empty() && c.delayed.begin()->first <= c.time) {
        c.facts.insert(c.delayed.begin()->second);
        c.delayed.erase(c.delayed.begin());
      }
      push(std::move(c));
    }
  }
  return std::nullopt;
}


// The random assembly cell of `seed`, compiled, with its least makespan by uniform-cost search;
// nothing when that search would need more than 5,000 states.
struct AssemblyCase {
  CompiledRules rules;
  Time optimum;
};
inline std::optional<AssemblyCase> assembly_case(unsigned seed) {
  std::mt19937 rng(seed);
  Files files = random_assembly_cell(rng);
  Compilation c(files);
  INFO("seed " << seed << "\n" << files["main.fas"] << c.rendered());
  REQUIRE(c.result.checked);
  AssemblyCase out{compile_rule_set(*c.result.checked), Time()};
  std::optional<Time> want = uniform_cost(out.rules, 5000);
  REQUIRE(want);
  if (*want < Time()) return std::nullopt;  // too large for the reference search
  out.optimum = *want;
  return out;
}

}  // namespace fas::test
