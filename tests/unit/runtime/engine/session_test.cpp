#include <doctest/doctest.h>

#include "engine/chain_session.h"
#include "test_support.h"

using namespace fas;

namespace {
std::shared_ptr<const CompiledRules> compile(const std::string& text) {
  std::string errors;
  auto rs = test::compile_text(text, &errors);
  INFO(errors);
  REQUIRE(rs);
  return std::make_shared<const CompiledRules>(std::move(*rs));
}

struct Run {
  std::vector<std::string> lines;  // "time rule"
  double end = 0;
};

Run run(const std::string& text, int max = 100) {
  ChainSession s(compile(text));
  Run r;
  for (int i = 0; i < max; ++i) {
    auto f = s.step();
    if (!f) break;
    r.lines.push_back(fmt::format("{} {}", f->time.text(), s.rules().rule(f->rule).name));
  }
  r.end = s.time().units();
  return r;
}
}  // namespace

TEST_CASE("adds arrive after the delay; time advances only when nothing is enabled") {
  Run r = run(R"(states { (Robot ?r Ready) (Part ?p) (Done ?p) }
    init { (Robot A Ready) (Part 1) (Part 2) }
    rule work { pre (Robot ?r Ready) (Part ?p) delete (Robot ?r Ready) (Part ?p)
                add (Robot ?r Ready) (Done ?p) delay 4 })");
  CHECK(r.lines == std::vector<std::string>{"0 work", "4 work"});
  CHECK(r.end == 8);
}

TEST_CASE("higher priority fires first; among equals the most recent match") {
  Run r = run(R"(states { (A ?x) (B ?x) (Log ?x) }
    init { (A 1) (A 2) (B 1) }
    rule low { pre (A ?x) delete (A ?x) priority 1 }
    rule high { pre (B ?x) delete (B ?x) priority 2 })");
  // high first; then low on (A 2), the newer fact, before (A 1).
  CHECK(r.lines == std::vector<std::string>{"0 high", "0 low", "0 low"});
}

TEST_CASE("refraction: a match fires once, even when the rule deletes nothing") {
  Run r = run(R"(states { (A ?x) (B ?x) } init { (A 1) (A 2) }
    rule copy { pre (A ?x) add (B ?x) })");
  CHECK(r.lines.size() == 2);
}

TEST_CASE("an unconditional rule fires at every period for each match that holds then") {
  Run r = run(R"(states { (Count ?n) (Limit ?n) } init { (Count 0) (Limit 3) }
    rule tick { pre (Count ?n) (Limit ?m) ?n < ?m delete (Count ?n) add (Count ?n + 1)
                unconditional every 5 })");
  CHECK(r.lines == std::vector<std::string>{"5 tick", "10 tick", "15 tick"});
  CHECK(r.end == 15);
}

TEST_CASE("a run ends when nothing is enabled and nothing is pending") {
  ChainSession s(compile("states { (A ?x) } init { (A 1) } rule r { pre (A ?x) delete (A ?x) }"));
  CHECK(s.step());
  CHECK_FALSE(s.step());
  CHECK(s.facts().size() == 0);
}

TEST_CASE("a delay lookup reads the duration from the matched time table") {
  Run r = run(R"(states { (Robot ?r Ready) (Time ?r ?op ?d:num) (Job ?j) }
    init { (Robot A Ready) (Time A weld 2.5) (Job 1) (Job 2) }
    rule weld { pre (Robot ?r Ready) (Job ?j) delete (Robot ?r Ready) (Job ?j)
                add (Robot ?r Ready) delay (Time ?r weld) })");
  CHECK(r.lines == std::vector<std::string>{"0 weld", "2.5 weld"});
  CHECK(r.end == 5);
}

TEST_CASE("a right-hand side that cannot be computed stops the run with the rule's name") {
  ChainSession s(compile(R"(states { (A ?x) (B ?x) } init { (A x) }
    rule bad { pre (A ?v) delete (A ?v) add (B ?v + 1) })"));
  CHECK_THROWS_WITH_AS(s.step(), doctest::Contains("rule bad"), RunError);
}

TEST_CASE("the goal is watched by the network") {
  ChainSession s(compile(R"(states { (A ?x) (Done) } init { (A 1) }
    rule finish { pre (A ?x) delete (A ?x) add (Done) delay 3 }
    goal (Done))"));
  CHECK_FALSE(s.goal_holds());
  s.step();
  CHECK_FALSE(s.goal_holds());
  CHECK(s.pending() == 1);
  CHECK_FALSE(s.step());
  CHECK(s.goal_holds());
  CHECK(s.time().units() == 3);
}

TEST_CASE("initial facts given apart from the rule set run as the rule set's own would") {
  const char* text = R"(states { (A ?x) (B ?x) (Log ?x) }
    init { (A 1) (A 2) (B 1) }
    rule low { pre (A ?x) delete (A ?x) add (Log ?x) priority 1 }
    rule high { pre (B ?x) delete (B ?x) priority 2 })";
  auto whole = compile(text);
  CompiledRules stripped = *whole;
  FactList init = std::exchange(stripped.init, FactList());
  REQUIRE(init.size() == 3);
  ChainSession a(whole), b(std::make_shared<const CompiledRules>(std::move(stripped)), std::move(init));
  CHECK(b.rules().init.empty());
  CHECK(b.facts().size() == 3);
  for (int i = 0; i < 10; ++i) {
    auto fa = a.step(), fb = b.step();
    REQUIRE(fa.has_value() == fb.has_value());
    if (!fa) break;
    CHECK(fa->rule == fb->rule);
    CHECK(fa->facts == fb->facts);
    CHECK(fa->matched == fb->matched);
  }
  CHECK(b.facts().size() == 2);  // (Log 1) (Log 2)
}

TEST_CASE("a session reports the matched facts' fields unless told not to") {
  const char* text = R"(states { (A ?x) (Log ?x) } init { (A 1) }
    rule r { pre (A ?x) delete (A ?x) add (Log ?x) action (saw ?x) })";
  for (bool report : {true, false}) {
    CAPTURE(report);
    ChainSession s(compile(text));
    if (!report) s.set_report_matched(false);
    auto f = s.step();
    REQUIRE(f);
    CHECK(f->facts.size() == 1);
    CHECK(f->actions.size() == 1);
    if (report) {
      REQUIRE(f->matched.size() == 1);
      CHECK(f->matched[0].size() == 2);
      CHECK(f->matched[0][1] == Value::integer(1));
    } else {
      CHECK(f->matched.empty());
    }
  }
}
