// Explain against the matchers: at every step of chain runs of the shipped examples, a rule is
// explained as matched exactly when the naive matcher finds its matches, with as many; the goal
// as met exactly when it holds; and a rule not matched names a condition after a partial match
// that really holds.
#include <memory>

#include <doctest/doctest.h>

#include "engine/chain_session.h"
#include "explain/explain.h"
#include "match/naive_matcher.h"
#include "test_support.h"

using namespace fas;

namespace {

void check_explanations(const CompiledRules& rs, const WorkingMemory& wm, bool goal_holds) {
  NaiveMatcher naive(rs);
  std::vector<std::size_t> want(rs.rules.size(), 0);
  for (bool periodic : {false, true})
    for (const Activation& a : naive.activations(wm, periodic)) ++want[a.rule.index()];
  std::vector<Explanation> es = explain_rules(rs, wm);
  REQUIRE(es.size() == rs.rules.size());
  for (std::size_t i = 0; i < es.size(); ++i) {
    const Explanation& e = es[i];
    INFO("rule " << e.name);
    CHECK(e.name == rs.rules[i].name);
    CHECK_FALSE(e.cut);
    CHECK(e.matches == want[i]);
    if (e.matches > 0 || !rs.rules[i].terminal.valid()) continue;
    CHECK(e.held < e.conditions.size());
    CHECK_FALSE(e.failing.empty());
    CHECK_FALSE(e.why.empty());
    // The partial match's facts are facts of the state.
    for (const auto& f : e.partial) CHECK(wm.find(f).valid());
  }
  std::vector<Explanation> g = explain_goal(rs, wm);
  REQUIRE(g.size() == (rs.goal ? 1u : 0u));
  if (!g.empty()) CHECK(g[0].enabled() == goal_holds);
}

void check_run(const std::vector<std::string>& files, std::size_t max_steps, std::size_t least_steps) {
  auto rs = std::make_shared<const CompiledRules>(test::compile_files(files));
  ChainSession s(rs);
  std::size_t steps = 0;
  do {
    check_explanations(*rs, s.facts(), s.goal_holds());
  } while (++steps < max_steps && s.step());
  CHECK(steps >= least_steps);
}

}  // namespace

TEST_CASE("explain agrees with the naive matcher at every step of the base-cylinder run") {
  check_run({"examples/base-cylinder/base_cylinder.fas"}, 100, 3);  // op1, op2, then the goal
}

TEST_CASE("explain agrees with the naive matcher along the workstation's and the two-robot cell's runs") {
  check_run({"examples/workstation/workstation.fas", "examples/workstation/orders/SHRC.fas"}, 60, 10);
  check_run({"examples/two-robot-cell/instances/flashlight.fas"}, 60, 10);
}

TEST_CASE("explain names the delayed facts that will meet a failing pattern, with when") {
  auto rs = std::make_shared<const CompiledRules>(
      test::compile_files({"examples/workstation/workstation.fas", "examples/workstation/orders/SHRC.fas"}));
  ChainSession s(rs);
  while (s.time() < test::units(2) && s.step()) {
  }
  REQUIRE(s.pending() > 0);
  std::vector<Explanation> es = explain_rules(*rs, s.facts(), s.pending_facts());
  // acquire waits for the controller: (Controller Free) arrives when the running action ends.
  REQUIRE(es[0].name == "acquire");
  CHECK_FALSE(es[0].enabled());
  REQUIRE(es[0].coming.size() == 1);
  CHECK(es[0].coming[0].fact[0].to_string(rs->symbols) == "Controller");
  CHECK(es[0].coming[0].at > s.time());
  // Without the delayed list, nothing is said to be coming.
  CHECK(explain_rules(*rs, s.facts())[0].coming.empty());
}

TEST_CASE("explain names the failing test, the join and the blocking fact") {
  auto rs = test::compile_text(R"(
    states { (Ready ?r) (Sites ?r ?k:int) (Busy ?r) }
    init { (Ready R1) (Ready R2) (Sites R1 0) (Sites R2 3) (Busy R2) }
    rule go { pre (Ready ?r) (Sites ?r ?k) ?k > 0 not (Busy ?r) delete (Ready ?r) delay 1 }
    rule one { pre (Sites R1 ?k) ?k > 0 add (Ready R1) delay 1 }
  )");
  REQUIRE(rs);
  WorkingMemory wm;
  for (const auto& f : rs->init) wm.insert(f);
  std::vector<Explanation> es = explain_rules(*rs, wm);
  REQUIRE(es.size() == 2);
  // go: R2 passes the sites test, then the `not` sees (Busy R2).
  CHECK(es[0].held == 2);
  CHECK(es[0].failing == "not (Busy R2)");
  REQUIRE(es[0].closest.size() == 1);
  CHECK(es[0].closest[0].fact[1].to_string(rs->symbols) == "R2");
  // one: (Sites R1 0) fails ?k > 0.
  CHECK(es[1].held == 0);
  REQUIRE(es[1].closest.size() == 1);
  CHECK(es[1].closest[0].reason == "?k > 0 is false (0 > 0)");
}
