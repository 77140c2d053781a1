// The public API (fas/session.h) as a host uses it: events in, decisions out, one error style.
#include <doctest/doctest.h>

#include <thread>

#include "fas/error.h"
#include "fas/session.h"
#include "test_support.h"

using namespace fas;

namespace {

RuleSet rules(const std::string& text) {
  std::string errors;
  auto rs = test::compile_text(text, &errors);
  INFO(errors);
  REQUIRE(rs);
  return RuleSet(std::make_shared<const CompiledRules>(std::move(*rs)));
}

// Two robots, parts that come; each job takes 4; the goal: every part done.
const char* kCell = R"(states { (Ready ?r) (Part ?p:int) (Done ?p:int) (Want ?n:int) }
  init { (Ready A) (Ready B) }
  rule work { pre (Ready ?r) (Part ?p) delete (Ready ?r) (Part ?p) add (Ready ?r) (Done ?p)
              action (do ?r ?p) delay 4 }
  goal { not (Part ?_) })";

ErrorKind kind_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.kind();
  }
  FAIL("no fas::Error");
  return ErrorKind::Load;
}

}  // namespace

TEST_CASE("firings reach the callback with their actions' bound values; operations end at their planned time") {
  Session s(rules(kCell));
  std::vector<std::string> seen;
  s.on_firing([&](const Firing& f) { seen.push_back(f.time.text() + " " + f.rule + " " + to_string(f.actions.at(0))); });
  CHECK(s.assert_fact({"Part", 1}));
  CHECK_FALSE(s.assert_fact({"Part", 1}));  // there already
  s.assert_fact_at({"Part", 2}, test::units(1));
  auto f = s.step();
  REQUIRE(f);
  CHECK(f->operation != 0);
  CHECK(s.operations().size() == 1);
  CHECK(s.operations()[0].planned_end == test::units(4));
  CHECK(s.next_event() == test::units(1));
  s.step();  // the clock to 1, (Part 2) in, the other robot takes it
  CHECK(seen == std::vector<std::string>{"0 work (do B 1)", "1 work (do A 2)"});
  s.advance(test::units(4));
  CHECK(s.operations().size() == 1);  // the first ended at 4, the second ends at 5
  CHECK(s.time() == test::units(4));
  CHECK(s.goal_holds());
}

TEST_CASE("reported completion: adds come only when the host says, early or late") {
  SessionOptions o;
  o.completion = Completion::Reported;
  Session s(rules(kCell), o);
  s.assert_fact({"Part", 1});
  auto f = s.step();
  REQUIRE(f);
  s.advance(test::units(10));  // late: still under way
  CHECK(s.operations().size() == 1);
  CHECK(s.next_event() == test::units(10));  // overdue: expected now
  auto count = [&](const char* name) {
    int n = 0;
    for (const Fact& fact : s.facts()) n += fact[0].text() == name;
    return n;
  };
  CHECK(count("Done") == 0);
  s.finished(f->operation);
  CHECK(count("Done") == 1);
  CHECK(count("Ready") == 2);
  CHECK(kind_of([&] { s.finished(f->operation); }) == ErrorKind::Input);  // once only
}

TEST_CASE("bad events throw fas::Error(Input) and change nothing") {
  Session s(rules(kCell));
  s.assert_fact({"Part", 1});
  std::vector<Fact> before = s.facts();
  CHECK(kind_of([&] { s.assert_fact({"Part", "one"}); }) == ErrorKind::Input);
  CHECK(kind_of([&] { s.assert_fact({"Robot", "A"}); }) == ErrorKind::Input);
  CHECK(kind_of([&] { s.assert_fact({}); }) == ErrorKind::Input);
  CHECK(kind_of([&] { s.retract_fact({"Part", 7}); }) == ErrorKind::Input);
  s.advance(test::units(2));
  CHECK(kind_of([&] { s.advance(test::units(1)); }) == ErrorKind::Input);
  CHECK(kind_of([&] { s.assert_fact_at({"Part", 3}, test::units(1)); }) == ErrorKind::Input);
  CHECK(s.facts() == before);
  s.retract_fact({"Part", 1});
  CHECK(s.facts().size() == before.size() - 1);
}

TEST_CASE("decide: one choice fires without a search; several are searched, the schedule behind the choice") {
  std::string cell = kCell;
  cell.replace(cell.find("not (Part ?_)"), 13, "(Done 1)");  // the goal: part 1 done
  Session s(rules(cell));
  s.assert_fact({"Part", 1});
  Decision d = s.decide();
  // Two robots could take it: two activations, so a search.
  CHECK(d.searched);
  REQUIRE(d.fired);
  CHECK(d.schedule.proven());
  CHECK(d.schedule.makespan == test::units(4));
  CHECK(d.schedule.steps.at(0).rule == "work");
  CHECK(d.schedule.steps.at(0).actions == d.fired->actions);
  s.assert_fact({"Part", 2});
  d = s.decide();
  CHECK_FALSE(d.searched);  // one robot ready: one choice
  CHECK(d.fired);
  d = s.decide();
  CHECK_FALSE(d.fired);  // nothing enabled; the operations end at 4
  CHECK(d.next_event == test::units(4));
  CHECK(s.stats().decisions == 3);
  CHECK(s.stats().searched == 1);
}

TEST_CASE("a rule whose right-hand side cannot be computed: fas::Error(Run) naming it, nothing changed") {
  Session s(rules(R"(states { (N ?n:int) (M ?n:int) } init { (N 9223372036854775807) }
    rule grow { pre (N ?n) delete (N ?n) add (M ?n + 1) })"));
  std::vector<Fact> before = s.facts();
  try {
    s.step();
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::Run);
    CHECK(e.rule() == "grow");
  }
  CHECK(s.facts() == before);
}

TEST_CASE("load errors are fas::Error(Load) naming the file") {
  try {
    RuleSet::load_file("/nonexistent/cell.fasb");
    FAIL("loaded");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::Load);
    CHECK(std::string(e.what()).starts_with("/nonexistent/cell.fasb: "));
  }
  CHECK(kind_of([] { RuleSet::load_memory("FASB but not really"); }) == ErrorKind::Load);
}

TEST_CASE("sessions on one rule set in two threads share nothing: each plays as it would alone") {
  RuleSet rs = rules(kCell);
  auto play = [&rs](int parts, std::vector<std::string>* out) {
    Session s(rs);
    s.on_firing([out](const Firing& f) { out->push_back(f.time.text() + " " + to_string(f.actions.at(0))); });
    for (int p = 0; p < parts; ++p) s.assert_fact_at({"Part", p}, test::units(p));
    for (int i = 0; i < 1000; ++i) {
      if (s.goal_holds() && !s.next_event().finite()) break;
      Decision d = s.decide();
      if (!d.fired) {
        if (!d.next_event.finite()) break;
        s.advance(d.next_event);
      }
    }
  };
  std::vector<std::string> alone_a, alone_b, a, b;
  play(12, &alone_a);
  play(7, &alone_b);
  std::thread t1(play, 12, &a), t2(play, 7, &b);
  t1.join();
  t2.join();
  CHECK(a == alone_a);
  CHECK(b == alone_b);
  CHECK(alone_a.size() == 12);
}

TEST_CASE("Field: text is a symbol, numbers keep their kind, facts print as in a .fas file") {
  Fact f{"Arrival", 3, 2.5, "u1", Field::string("a \"b\"")};
  CHECK(f[0].kind() == Field::Kind::Symbol);
  CHECK(f[1].kind() == Field::Kind::Int);
  CHECK(f[2].kind() == Field::Kind::Decimal);
  CHECK(to_string(f) == "(Arrival 3 2.5 u1 \"a \\\"b\\\"\")");
  CHECK(Field(1) != Field(1.0));
  CHECK(Field("x") != Field::string("x"));
}

TEST_CASE("plan with threads: the serial makespan and proof on the two-robot cell") {
  RuleSet rs(std::make_shared<const CompiledRules>(
      test::compile_files({"examples/two-robot-cell/instances/pump-flashlight.fas"})));
  Session s(rs);
  PlanOptions one;
  one.tt_mb = 16;
  PlanOptions two = one;
  two.threads = 2;
  Schedule a = s.plan(one), b = s.plan(two);
  REQUIRE(a.proven());
  REQUIRE(b.proven());
  CHECK(a.makespan == test::units(25));  // examples/two-robot-cell/README.md
  CHECK(b.makespan == a.makespan);
  CHECK(b.proof == a.proof);
  CHECK(s.facts().size() > 0);  // planning changed nothing
  CHECK(s.time() == Time());
}
