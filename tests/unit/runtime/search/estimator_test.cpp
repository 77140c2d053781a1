// The assembly heuristic never overestimates: on every reachable decision state of the
// workstation (each arrival order of the flashlight), it is at most the optimal remaining time
// that an exhaustive search (IDA* with the zero estimate) finds from that state. And the estimate
// the search keeps from deltas always equals a recount.
#include <doctest/doctest.h>

#include <random>
#include <set>

#include "compile_rule_set.h"
#include "detail/search.h"
#include "engine/environment.h"
#include "search/estimator.h"
#include "test_support.h"

using namespace fas;

namespace {

CompiledRules workstation(const std::string& order) {
  return test::compile_files({"examples/workstation/workstation.fas", "examples/workstation/orders/" + order + ".fas"});
}

using FactSet = std::vector<std::vector<Value>>;

// Every state reachable where nothing is on its way (the decision points), as its facts.
void decision_states(Environment& env, std::set<std::uint64_t>& seen, std::vector<FactSet>& out, int depth) {
  if (depth > 40 || !seen.insert(env.hash()).second) return;
  if (!env.pending()) {
    FactSet facts;
    for (FactId f : env.facts().by_tag()) facts.emplace_back(env.facts().fields(f).begin(), env.facts().fields(f).end());
    out.push_back(std::move(facts));
  }
  if (env.goal_holds()) return;
  std::vector<Activation> acts;
  env.activations(acts);
  for (const Activation& a : acts) {
    auto m = env.mark();
    EvaluatedFiring e;
    env.fire(a, e);
    decision_states(env, seen, out, depth + 1);
    env.undo(m);
  }
  if (acts.empty()) {
    auto m = env.mark();
    if (env.advance()) decision_states(env, seen, out, depth + 1);
    env.undo(m);
  }
}

}  // namespace

TEST_CASE("the assembly estimate is admissible on every decision state of the workstation") {
  std::size_t states = 0, informative = 0;
  for (const char* order : {"CSRH", "SHRC", "HRSC", "RCHS", "HSCR", "SCRH"}) {
    CompiledRules rs = workstation(order);
    REQUIRE(rs.heuristic.kind == Heuristic::Kind::Assembly);
    Environment env(rs, MatchKind::Incremental);
    std::set<std::uint64_t> seen;
    std::vector<FactSet> found;
    decision_states(env, seen, found, 0);
    search::Estimator estimator(rs);
    for (const FactSet& facts : found) {
      // The same rules from this state, searched exhaustively with the zero estimate.
      CompiledRules from = rs;
      from.init = FactList(facts);
      from.heuristic = Heuristic{};
      SearchOptions o;
      o.tt_mb = 1;
      SearchResult truth = plan_schedule(from, o);
      WorkingMemory wm;
      for (const auto& f : facts) wm.insert(f);
      Time h = estimator.estimate(wm, std::vector<std::vector<Value>>{});
      CAPTURE(order);
      if (!truth.found) continue;  // a dead end: any estimate is admissible
      CHECK(h <= truth.makespan);
      informative += h > Time() && h == truth.makespan;
      ++states;
    }
  }
  CHECK(states > 200);
  CHECK(informative > 20);  // the estimate is often exact, not trivially low
}

TEST_CASE("the estimate kept from the environment's deltas equals a recount, through fires, time and undo") {
  CompiledRules rs = test::compile_files({"examples/two-robot-cell/instances/pump-flashlight.fas"});
  REQUIRE(rs.heuristic.kind == Heuristic::Kind::Assembly);
  Environment env(rs, MatchKind::Incremental);
  search::Estimator tracked(rs), fresh(rs);
  env.track(tracked);
  std::mt19937 rng(11);
  std::size_t checks = 0, distinct = 0, after_checks = 0, after_differs = 0;
  Time last = Time::ticks(-1);
  // Random walks from the start: down by firing or advancing, back up by undoing a few steps.
  std::vector<Environment::Mark> marks;
  for (int step = 0; step < 4000; ++step) {
    Time want = fresh.estimate(env.facts(), env.pending_facts());
    REQUIRE(tracked.current() == want);
    ++checks;
    distinct += want != last;
    last = want;
    std::vector<Activation> acts;
    env.activations(acts);
    // What Sort reads: the estimate after each child's firing, from the counts alone, equals the
    // estimate once the firing is done (and leaves the counts as they were).
    for (const Activation& a : acts) {
      EvaluatedFiring e;
      evaluate_firing(rs, env.facts(), a, e);
      Time predicted = tracked.after(env.facts(), e);
      REQUIRE(tracked.current() == want);
      Environment::Mark m = env.mark();
      env.fire(a, e);
      REQUIRE(predicted == tracked.current());
      env.undo(m);
      ++after_checks;
      after_differs += predicted != want;
    }
    bool up = env.goal_holds() || (acts.empty() && !env.pending()) || (!marks.empty() && rng() % 4 == 0);
    if (up) {
      if (marks.empty()) break;
      std::size_t back = 1 + rng() % std::min<std::size_t>(marks.size(), 5);
      env.undo(marks[marks.size() - back]);
      marks.resize(marks.size() - back);
      continue;
    }
    marks.push_back(env.mark());
    if (acts.empty()) {
      REQUIRE(env.advance());
    } else {
      EvaluatedFiring e;
      env.fire(acts[rng() % acts.size()], e);
    }
  }
  CHECK(checks > 1000);
  CHECK(distinct > 100);  // the walk went through many different estimates
  CHECK(after_checks > 1000);
  CHECK(after_differs > 100);  // firings that change the estimate were among them
}
