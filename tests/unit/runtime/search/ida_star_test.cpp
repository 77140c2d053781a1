// IDA*'s makespans against an independent uniform-cost search over the same environments, on
// seeded random cells, with every combination of the enhancements; and the incremental and
// naive matchers giving the same schedules and node counts.
#include <doctest/doctest.h>

#include <map>
#include <queue>
#include <random>
#include <set>

#include <fmt/format.h>

#include "engine/firing.h"
#include "fas/search.h"
#include "match/naive_matcher.h"
#include "test_support.h"

using namespace fas;

namespace {

// Robots with their own speed per job kind, jobs with durations and precedences: the optimal
// schedule is an unrelated-machines problem that a greedy agenda order does not solve.
std::string random_cell(std::mt19937& rng) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  int robots = 1 + pick(3), jobs = 2 + pick(3);
  std::string out = R"(states { (Robot ?r Ready) (Job ?j ?kind ?d:int) (Speed ?r ?kind ?s:int)
  (After ?j ?before) (Done ?j) (Started ?j) }
init {)";
  for (int r = 0; r < robots; ++r) {
    out += fmt::format(" (Robot r{} Ready)", r);
    for (int k = 0; k < 2; ++k) out += fmt::format(" (Speed r{} k{} {})", r, k, 1 + pick(3));
  }
  for (int j = 0; j < jobs; ++j) {
    out += fmt::format(" (Job j{} k{} {})", j, pick(2), 1 + pick(4));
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

bool less_values(const std::vector<Value>& a, const std::vector<Value>& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](const Value& x, const Value& y) {
    if (x.kind() != y.kind()) return x.kind() < y.kind();
    return x.as_int() < y.as_int();
  });
}

bool less_entries(const std::pair<double, std::vector<Value>>& a, const std::pair<double, std::vector<Value>>& b) {
  if (a.first != b.first) return a.first < b.first;
  return less_values(a.second, b.second);
}

// Uniform-cost search over environments kept as values: facts, delayed entries and time.
struct State {
  std::set<std::vector<Value>, bool (*)(const std::vector<Value>&, const std::vector<Value>&)> facts{less_values};
  std::multiset<std::pair<double, std::vector<Value>>, bool (*)(const std::pair<double, std::vector<Value>>&, const std::pair<double, std::vector<Value>>&)> delayed{less_entries};
  double time = 0;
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

std::optional<double> uniform_cost(const RuleSet& rs) {
  NaiveMatcher naive(rs);
  auto load = [&](const State& s, WorkingMemory& wm) {
    for (const auto& f : s.facts) wm.insert(f);
  };
  State root;
  for (const auto& f : rs.init) root.facts.insert(f);
  auto cmp = [](const State& a, const State& b) { return b.time < a.time; };
  std::priority_queue<State, std::vector<State>, decltype(cmp)> open(cmp);
  std::set<State> seen;
  open.push(root);
  while (!open.empty()) {
    State s = open.top();
    open.pop();
    if (!seen.insert(s).second) continue;
    WorkingMemory wm;
    load(s, wm);
    if (naive.goal_matches(wm) > 0) return s.time;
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
        if (e.delay == 0) c.facts.insert(f);
        else c.delayed.insert({s.time + e.delay, f});
      }
      open.push(std::move(c));
    }
    if (acts.empty() && !s.delayed.empty()) {
      State c = s;
      c.time = c.delayed.begin()->first;
      while (!c.delayed.empty() && c.delayed.begin()->first <= c.time) {
        c.facts.insert(c.delayed.begin()->second);
        c.delayed.erase(c.delayed.begin());
      }
      open.push(std::move(c));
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
    std::optional<double> want = uniform_cost(*rs);
    for (int combo = 0; combo < 8; ++combo) {
      SearchOptions o;
      o.sort = combo & 1;
      o.cycle = combo & 2;
      o.trans = combo & 4;
      o.tt_mb = 1;
      SearchResult r = plan_schedule(*rs, o);
      CAPTURE(combo);
      REQUIRE(r.found == want.has_value());
      if (!want) continue;
      CHECK(r.optimal);
      CHECK(r.makespan == *want);
    }
    solved += want.has_value();
  }
  CHECK(solved > 150);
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

TEST_CASE("a budget that ends the search gives the agenda's schedule, not proven optimal") {
  std::mt19937 rng(7);
  auto rs = test::compile_text(random_cell(rng));
  REQUIRE(rs);
  SearchOptions o;
  o.max_nodes = 2;
  SearchResult r = plan_schedule(*rs, o);
  CHECK_FALSE(r.optimal);
  CHECK(r.stopped_by == "max-nodes");
  CHECK(r.found);
}

TEST_CASE("an unconditional tick fires on the facts that arrive at its instant, as a chain run does") {
  auto rs = test::compile_text(R"(states { (A) (B) (C) } init { (A) }
    rule start { pre (A) delete (A) add (B) delay 5 }
    rule tick { pre (B) delete (B) add (C) unconditional every 5 }
    goal (C))");
  REQUIRE(rs);
  SearchResult r = plan_schedule(*rs, SearchOptions{});
  REQUIRE(r.found);
  CHECK(r.makespan == 5);  // B arrives at 5 and the tick at 5 sees it
}
