// IDA*'s makespans against an independent uniform-cost search over the same environments, on
// seeded random cells, with every combination of the enhancements; and the incremental and
// naive matchers giving the same schedules and node counts.
#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <queue>
#include <sstream>
#include <random>
#include <set>

#include <fmt/format.h>

#include "compile_rule_set.h"
#include "engine/firing.h"
#include "detail/search.h"
#include "match/naive_matcher.h"
#include "search/symmetry.h"
#include "test_support.h"

using namespace fas;

namespace {

// Robots with their own speed per job kind, jobs with durations and precedences: the optimal
// schedule is an unrelated-machines problem that a greedy agenda order does not solve. With
// `decimals`, job durations have that many decimals (1.4, 2.35), whose sums floating point misses.
// `identical`: every robot has the same speeds (interchangeable robots, search/symmetry.h).
std::string random_cell(std::mt19937& rng, int decimals = 0, bool identical = false) {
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
std::string random_line_graph(std::mt19937& rng, const std::string& name, int n) {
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
test::Files random_assembly_cell(std::mt19937& rng) {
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

bool less_values(const std::vector<Value>& a, const std::vector<Value>& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](const Value& x, const Value& y) {
    if (x.kind() != y.kind()) return x.kind() < y.kind();
    return x.as_int() < y.as_int();
  });
}

bool less_entries(const std::pair<Time, std::vector<Value>>& a, const std::pair<Time, std::vector<Value>>& b) {
  if (a.first != b.first) return a.first < b.first;
  return less_values(a.second, b.second);
}

// Uniform-cost search over environments kept as values: facts, delayed entries and time.
struct State {
  std::set<std::vector<Value>, bool (*)(const std::vector<Value>&, const std::vector<Value>&)> facts{less_values};
  std::multiset<std::pair<Time, std::vector<Value>>, bool (*)(const std::pair<Time, std::vector<Value>>&, const std::pair<Time, std::vector<Value>>&)> delayed{less_entries};
  Time time;
  bool operator<(const State& o) const {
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
std::optional<Time> uniform_cost(const CompiledRules& rs, std::size_t max_states = SIZE_MAX) {
  NaiveMatcher naive(rs);
  auto load = [&](const State& s, WorkingMemory& wm) {
    for (const auto& f : s.facts) wm.insert(f);
  };
  State root;
  for (const auto& f : rs.init) root.facts.insert(f);
  auto cmp = [](const State& a, const State& b) { return b.time < a.time; };
  std::priority_queue<State, std::vector<State>, decltype(cmp)> open(cmp);
  // A state's time is part of it, so the first path to a state is as cheap as any: states are
  // kept once, when first generated.
  std::set<State> seen;
  auto push = [&](State&& c) {
    if (seen.insert(c).second) open.push(std::move(c));
  };
  push(State(root));
  while (!open.empty()) {
    State s = open.top();
    open.pop();
    WorkingMemory wm;
    load(s, wm);
    if (naive.goal_matches(wm) > 0) return s.time;
    if (seen.size() > max_states) return Time::ticks(-1);
    auto acts = naive.activations(wm);
    for (const Activation& a : acts) {
      EvaluatedFiring e;
      evaluate_firing(rs, wm, a, e);
      State c = s;
      for (FactId d : e.deletes) {
        auto fields = wm.fields(d);
        c.facts.erase(std::vector<Value>(fields.begin(), fields.end()));
      }
      for (auto& f : e.adds) {
        if (e.delay == Time()) c.facts.insert(f);
        else c.delayed.insert({s.time + e.delay, f});
      }
      push(std::move(c));
    }
    if (acts.empty() && !s.delayed.empty()) {
      State c = s;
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

}  // namespace

TEST_CASE("IDA* finds the optimal makespan on 200 random cells, with every enhancement on and off") {
  int solved = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::mt19937 rng(seed);
    std::string text = random_cell(rng);
    std::string errors;
    auto rs = test::compile_text(text, &errors);
    INFO("seed " << seed << "\n" << text << errors);
    REQUIRE(rs);
    std::optional<Time> want = uniform_cost(*rs);
    for (int combo = 0; combo < 16; ++combo) {
      SearchResult r = plan_schedule(*rs, test::enhancements(combo));
      CAPTURE(combo);
      REQUIRE(r.found == want.has_value());
      if (!want) continue;
      CHECK(r.proven());
      CHECK(r.makespan == *want);
    }
    solved += want.has_value();
  }
  CHECK(solved > 150);
}

TEST_CASE("decimal durations: IDA* proves the uniform-cost optimum, one iteration per hundredth at most") {
  // Seed 000's search over floating-point sums stalled: a bound of 22.2 met f values an ulp
  // above it for ever (shared/repro/decimal-stall). Times are exact ticks now.
  int solved = 0;
  for (int decimals : {1, 2}) {
    for (unsigned seed = 1; seed <= 60; ++seed) {
      std::mt19937 rng(seed * 7919 + static_cast<unsigned>(decimals));
      std::string text = random_cell(rng, decimals);
      auto rs = test::compile_text(text);
      INFO(text);
      REQUIRE(rs);
      std::optional<Time> want = uniform_cost(*rs);
      for (int combo : {0, 15}) {
        SearchOptions o = test::enhancements(combo);
        SearchResult r = plan_schedule(*rs, o);
        CAPTURE(combo);
        REQUIRE(r.found == want.has_value());
        if (!want) continue;
        CHECK(r.proven());
        CHECK(r.makespan == *want);
        // Every f is a sum of durations, a whole number of hundredths: each iteration's bound is
        // a new one of them.
        CHECK(r.stats.iterations <= static_cast<std::uint64_t>(r.makespan.units() * 100 + 1.5));
      }
      solved += want.has_value();
    }
  }
  CHECK(solved > 100);
}

TEST_CASE("IDA* with the assembly estimate finds the optimal makespan on random assembly cells") {
  // The estimate is not zero here, so Sort reorders and the commuting reduction's bound
  // checks matter; put_back makes it inconsistent (h rises when a part leaves a robot).
  int checked = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    test::Files files = random_assembly_cell(rng);
    test::Compilation c(files);
    INFO("seed " << seed << "\n" << files["main.fas"] << c.rendered());
    REQUIRE(c.result.checked);
    CompiledRules rs = compile_rule_set(*c.result.checked);
    std::optional<Time> want = uniform_cost(rs, 5000);
    REQUIRE(want);
    if (*want < Time()) continue;  // too large for the reference search
    ++checked;
    for (int combo = 0; combo < 16; ++combo) {
      SearchResult r = plan_schedule(rs, test::enhancements(combo));
      CAPTURE(combo);
      REQUIRE(r.found);
      CHECK(r.proven());
      CHECK(r.makespan == *want);
    }
  }
  CHECK(checked >= 45);
}

TEST_CASE("incremental and naive matching give the same schedule and the same node counts") {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng));
    REQUIRE(rs);
    SearchOptions inc, naive;
    inc.tt_mb = naive.tt_mb = 1;
    naive.naive = true;
    SearchResult a = plan_schedule(*rs, inc), b = plan_schedule(*rs, naive);
    CAPTURE(seed);
    REQUIRE(a.found == b.found);
    CHECK(a.makespan == b.makespan);
    REQUIRE(a.schedule.size() == b.schedule.size());
    for (std::size_t i = 0; i < a.schedule.size(); ++i) {
      CHECK(a.schedule[i].rule == b.schedule[i].rule);
      CHECK(a.schedule[i].time == b.schedule[i].time);
    }
    CHECK(a.stats.expanded == b.stats.expanded);
    CHECK(a.stats.generated == b.stats.generated);
  }
}

TEST_CASE("a budget ends the whole search, the first dive included, and leaves its best schedule and bound") {
  CompiledRules cell = test::compile_files({"examples/two-robot-cell/instances/pump-flashlight.fas"});
  for (std::uint64_t nodes : {1, 2, 10, 300, 5000}) {
    SearchOptions o;
    o.max_nodes = nodes;
    SearchResult r = plan_schedule(cell, o);
    CAPTURE(nodes);
    CHECK_FALSE(r.proven());
    CHECK(r.stopped_by == "max-nodes");
    CHECK(r.stats.expanded + r.stats.dive_expanded <= nodes);
    CHECK(r.lower_bound <= test::units(25));  // the optimum (examples/two-robot-cell/README.md)
    CHECK(r.lower_bound > Time());
  }
  // On random cells the dive finds a schedule within a small budget: the answer, not proven.
  int found = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng));
    REQUIRE(rs);
    SearchOptions o;
    o.tt_mb = 1;
    SearchResult best = plan_schedule(*rs, o);
    o.max_nodes = 400;
    SearchResult r = plan_schedule(*rs, o);
    CAPTURE(seed);
    CHECK(r.stats.expanded + r.stats.dive_expanded <= 400);
    if (!best.found || !r.found) continue;
    ++found;
    CHECK(r.makespan >= best.makespan);
    CHECK(r.lower_bound <= best.makespan);
    CHECK(r.proven() == (r.makespan == best.makespan && r.lower_bound == r.makespan));
    Time end;
    for (const PlanStep& step : r.schedule) end = std::max(end, step.time + step.duration);
    CHECK(end <= r.makespan);
  }
  CHECK(found >= 20);
}

TEST_CASE("under a budget the search stops as soon as its bound reaches the dive's makespan: proven") {
  std::mt19937 rng(7);
  auto rs = test::compile_text(random_cell(rng));
  REQUIRE(rs);
  SearchResult free = plan_schedule(*rs, SearchOptions{});
  REQUIRE(free.proven());
  SearchOptions o;
  o.max_nodes = 1000000;
  SearchResult r = plan_schedule(*rs, o);
  CHECK(r.proven());
  CHECK(r.stopped_by.empty());
  CHECK(r.makespan == free.makespan);
  CHECK(r.lower_bound == free.makespan);
  // The dive's schedule ends the iterations at its makespan: no more nodes than without it.
  CHECK(r.stats.dive_expanded > 0);
  CHECK(r.stats.expanded <= free.stats.expanded);
}

TEST_CASE("the first dive's probes stop at a loop the clock hides: the workstation under a budget") {
  // Buffer and retrieve the same part for ever: each state is new only by its time. A probe that
  // took it for progress ran 12,500 steps and spent the dive's whole quarter of the budget.
  CompiledRules rs = test::compile_files({"examples/workstation/workstation.fas", "examples/workstation/orders/CSHR.fas"});
  SearchOptions o;
  o.max_nodes = 1000000;
  SearchResult r = plan_schedule(rs, o);
  CHECK(r.proven());
  CHECK(r.makespan == test::units(9));
  CHECK(r.stats.dive_expanded < 50000);  // 2,000 probes of about nine steps, not 250,000 nodes
}

TEST_CASE("a hash collision never prunes a real path: forced collisions are caught, makespans kept") {
  // The state hash cut to 3 bits: nearly every Cycle and Trans probe meets another state with
  // its key; only the second hash tells them apart.
  int collided = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng));
    REQUIRE(rs);
    std::optional<Time> want = uniform_cost(*rs);
    SearchOptions o = test::enhancements(15);
    o.key_bits = 3;
    SearchResult r = plan_schedule(*rs, o);
    CAPTURE(seed);
    REQUIRE(r.found == want.has_value());
    if (!want) continue;
    CHECK(r.proven());
    CHECK(r.makespan == *want);
    collided += r.stats.hash_collisions > 0;
  }
  CHECK(collided > 20);
}

TEST_CASE("an interrupt stops the search at its next node, with what it has") {
  CompiledRules cell = test::compile_files({"examples/two-robot-cell/instances/pump-flashlight.fas"});
  std::atomic<bool> stop{true};
  SearchOptions o;
  o.interrupt = &stop;
  SearchResult r = plan_schedule(cell, o);
  CHECK(r.stopped_by == "interrupted");
  CHECK_FALSE(r.proven());
  CHECK(r.stats.expanded <= 1);
}

TEST_CASE("a plan of 100,000 firings: the search needs no machine stack of that depth") {
  auto rs = test::compile_text(R"(states { (N ?x:int) } init { (N 0) }
    rule step { pre (N ?x) ?x < 100000 delete (N ?x) add (N ?x + 1) }
    goal (N 100000))");
  REQUIRE(rs);
  SearchResult r = plan_schedule(*rs, SearchOptions{});
  REQUIRE(r.found);
  CHECK(r.proven());
  CHECK(r.schedule.size() == 100000);
  CHECK(r.makespan == Time());
}

TEST_CASE("an unconditional tick fires on the facts that arrive at its instant, as a chain run does") {
  auto rs = test::compile_text(R"(states { (A) (B) (C) } init { (A) }
    rule start { pre (A) delete (A) add (B) delay 5 }
    rule tick { pre (B) delete (B) add (C) unconditional every 5 }
    goal (C))");
  REQUIRE(rs);
  SearchResult r = plan_schedule(*rs, SearchOptions{});
  REQUIRE(r.found);
  CHECK(r.makespan == test::units(5));  // B arrives at 5 and the tick at 5 sees it
}

TEST_CASE("interchangeable constants: robots the rules never name, with mirrored static facts") {
  auto pairs = [](const std::string& text) {
    auto rs = test::compile_text(text);
    REQUIRE(rs);
    return search::Symmetry(*rs).pairs().size();
  };
  std::string rules = R"(
    states { (Ready ?r) (Speed ?r ?s:int) (Job ?j) (Done ?j) }
    rule go { pre (Ready ?r) (Speed ?r ?s) (Job ?j) delete (Job ?j) add (Done ?j) delay ?s }
    goal not (Job ?_)
  )";
  CHECK(pairs(rules + "init { (Ready a) (Ready b) (Speed a 2) (Speed b 2) (Job j1) }") == 1);
  // Different speeds: not interchangeable.
  CHECK(pairs(rules + "init { (Ready a) (Ready b) (Speed a 2) (Speed b 3) (Job j1) }") == 0);
  // A rule that names one of them: not interchangeable.
  CHECK(pairs(rules + "init { (Ready a) (Ready b) (Speed a 2) (Speed b 2) (Job j1) }\n"
                      "rule fix { pre (Ready a) (Job ?j) delete (Job ?j) delay 1 }") == 0);
}

TEST_CASE("the symmetry reduction keeps every makespan: random cells of identical robots, and the cell with 3 robots") {
  int pruned_cells = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng, seed % 3 == 0 ? 1 : 0, true));
    REQUIRE(rs);
    INFO("seed " << seed);
    std::optional<Time> want = uniform_cost(*rs);
    for (bool wait : {false, true}) {
      SearchOptions plain = test::enhancements(0b0111), sym = plain;
      plain.wait = sym.wait = wait;
      sym.symmetry = true;
      SearchResult a = plan_schedule(*rs, plain), b = plan_schedule(*rs, sym);
      REQUIRE(a.found == b.found);
      CHECK(a.makespan == b.makespan);
      if (wait && want) CHECK(b.makespan == *want);
      pruned_cells += b.stats.symmetry_prunes > 0;
    }
  }
  CHECK(pruned_cells > 20);
  // The two-robot cell's flashlight with a third robot, R3, as Adept and CRS are: the same
  // makespan. (Fewer nodes is not promised: a skipped child's states are not in the
  // transposition table for later siblings, and the count can rise.)
  auto read = [](const std::string& rel) {
    std::ifstream in(std::filesystem::path(FASC_SOURCE_DIR) / rel);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  std::string cell = read("examples/two-robot-cell/cell.fas");
  auto at = cell.find("  (Ready CRS)");
  REQUIRE(at != std::string::npos);
  cell.insert(at, "  (Ready R3) (Sites R3 4) (SiteCount R3 4)\n");
  std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("fasc-symmetry-{}", ::getpid());
  std::filesystem::create_directories(dir);
  std::string instance = read("examples/two-robot-cell/instances/flashlight.fas");
  instance.replace(instance.find("import \"../cell.fas\";"), 21, "import \"cell3.fas\";");
  instance.replace(instance.find("import \"../products/"), 20,
                   "import \"" + (std::filesystem::path(FASC_SOURCE_DIR) / "examples/two-robot-cell/products/").string());
  std::ofstream(dir / "cell3.fas") << cell;
  std::ofstream(dir / "main.fas") << instance;
  CompiledRules three = test::compile_files({(dir / "main.fas").string()});
  std::filesystem::remove_all(dir);
  // Adept and R3 only: CRS is also the name of one of the flashlight's subassemblies, which the
  // estimate reads, so it is never taken for interchangeable.
  search::Symmetry found(three);
  REQUIRE(found.pairs().size() == 1);
  CHECK(three.symbols.text(found.pairs()[0].first) == "Adept");
  CHECK(three.symbols.text(found.pairs()[0].second) == "R3");
  SearchOptions plain = test::enhancements(0b0111), sym = plain;
  sym.symmetry = true;
  SearchResult a = plan_schedule(three, plain), b = plan_schedule(three, sym);
  REQUIRE(a.proven());
  REQUIRE(b.proven());
  CHECK(a.makespan == b.makespan);
  CHECK(b.stats.symmetry_prunes > 0);
}
