// The environment's FactCounter contract (what the search's estimator follows): it is told of the
// facts of the state and the delayed list taken together, so that its count of each fact always
// equals a recount of both, through firings, arrivals (a duplicate's among them), time and undo.
#include <doctest/doctest.h>

#include <map>
#include <random>

#include "engine/environment.h"
#include "engine/firing.h"
#include "test_support.h"

using namespace fas;

namespace {

// A multiset of facts by their hash, as told.
struct Tally final : FactCounter {
  std::map<std::uint64_t, int> n;
  void count(std::span<const Value>, const FactHash& h, int delta) override {
    if ((n[h.main] += delta) == 0) n.erase(h.main);
  }
};

std::map<std::uint64_t, int> recount(const Environment& env) {
  std::map<std::uint64_t, int> n;
  for (FactId f : env.facts().by_tag()) ++n[fact_hash(env.facts().fields(f)).main];
  for (std::span<const Value> fields : env.pending_facts()) ++n[fact_hash(fields).main];
  return n;
}

std::uint64_t key(std::initializer_list<Value> fields) { return fact_hash(std::span<const Value>(fields.begin(), fields.size())).main; }

// `a` turns a token into a `Done` of the same number and the token back, both two units later; the
// first `Done 1` is there from the start, so the second arrives as a duplicate and is dropped.
constexpr const char* kRules = R"(states { (Tok ?x:int) (Done ?x:int) (Fin ?x:int) }
  init { (Tok 1) (Tok 2) (Done 1) }
  rule a { pre (Tok ?x) not (Fin ?x) delete (Tok ?x) add (Done ?x) (Tok ?x) delay 2 }
  rule b { pre (Done ?x) (Tok ?y) delete (Done ?x) add (Fin ?x) delay 1 }
  goal (Fin 1) (Fin 2))";

}  // namespace

TEST_CASE("a delayed fact arriving is no change to the counter; a duplicate's arrival is its leaving, and both undo") {
  auto rs = test::compile_text(kRules);
  REQUIRE(rs);
  Environment env(*rs, MatchKind::Incremental, Trail::On);
  Tally t;
  env.track(t);
  CHECK(t.n == recount(env));
  const std::uint64_t done1 = key({Value::symbol(rs->symbols.find("Done")), Value::integer(1)});
  const std::uint64_t tok1 = key({Value::symbol(rs->symbols.find("Tok")), Value::integer(1)});
  REQUIRE(t.n.at(done1) == 1);

  std::vector<Activation> acts;
  env.activations(acts);
  auto fire_a_on_1 = [&] {
    for (const Activation& a : acts)
      if (rs->rule(a.rule).name == "a" && env.facts().fields(a.facts[0])[1] == Value::integer(1)) {
        EvaluatedFiring e;
        env.fire(a, e);
        return true;
      }
    return false;
  };
  Environment::Mark start = env.mark();
  REQUIRE(fire_a_on_1());
  CHECK(t.n == recount(env));
  CHECK(t.n.at(done1) == 2);  // the one there and the one on its way
  CHECK(t.n.at(tok1) == 1);   // on its way back
  Environment::Mark before = env.mark();
  REQUIRE(env.advance());
  CHECK(t.n == recount(env));
  CHECK(t.n.at(done1) == 1);  // the duplicate dropped
  CHECK(t.n.at(tok1) == 1);   // arrived: the same count
  env.undo(before);
  CHECK(t.n == recount(env));
  CHECK(t.n.at(done1) == 2);
  env.undo(start);
  CHECK(t.n == recount(env));
  CHECK(t.n.at(done1) == 1);
}

TEST_CASE("random walks: the counter equals a recount of the state and the delayed list after every step") {
  auto rs = test::compile_text(kRules);
  REQUIRE(rs);
  for (MatchKind kind : {MatchKind::Incremental, MatchKind::Naive}) {
    Environment env(*rs, kind, Trail::On);
    Tally t;
    env.track(t);
    std::mt19937 rng(5);
    std::vector<Environment::Mark> marks;
    std::size_t steps = 0;
    for (int step = 0; step < 3000; ++step) {
      REQUIRE(t.n == recount(env));
      std::vector<Activation> acts;
      env.activations(acts);
      if (!marks.empty() && rng() % 4 == 0) {  // back up to an earlier step
        std::size_t k = rng() % marks.size();
        env.undo(marks[k]);
        marks.resize(k);
        continue;
      }
      marks.push_back(env.mark());
      bool moved = true;
      if (!acts.empty() && rng() % 3 != 0) {
        EvaluatedFiring e;
        env.fire(acts[rng() % acts.size()], e);
      } else {
        moved = env.advance();
      }
      if (!moved) {  // the end of a path: back up a step
        marks.pop_back();
        if (marks.empty()) continue;  // (at the start: a firing next time)
        env.undo(marks.back());
        marks.pop_back();
        continue;
      }
      ++steps;
    }
    CHECK(steps > 1500);
  }
}
