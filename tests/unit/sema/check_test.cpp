#include <doctest/doctest.h>

#include "test_support.h"

using fas::test::Compilation;
using fas::test::Files;
using fas::test::kinds_of;
using K = std::vector<std::string>;

namespace {
const char* kCell = R"(states {
  (Robot ?r Ready) (Robot ?r Busy) (Robot ?r Site ?s:int ?kind:sym ?p) (Fault ?r) (Time ?r ?op ?d:num)
}
init { (Robot A Ready) (Robot A Site 1 Base 1) (Time A op 2) }
)";
std::string cell(const std::string& rest) { return std::string(kCell) + rest; }
}  // namespace

TEST_CASE("Table 1's shape of rule checks: match, delete, add, delay lookup") {
  Compilation c(Files{{"m.fas", cell(R"(rule r {
    pre (Robot ?r Ready) (Robot ?r Site ?s Base ?p) not (Fault ?r)
    delete (Robot ?r Ready)
    add (Robot ?r Busy) (Robot ?r Site ?s Done ?p)
    delay (Time ?r op)
  })")}});
  CHECK(c.kinds().empty());
  REQUIRE(c.result.checked);
  CHECK(c.result.checked->rules.size() == 1);
}

TEST_CASE("the checked rule records patterns, deletes by index, and typed variables") {
  Compilation c(Files{{"m.fas", cell(R"(rule r {
    pre ?f <- (Robot ?r Ready) (Robot ?r Site ?s Base ?p) not (Fault ?r) ?s > 0
    delete ?f (Robot ?r Site ?s Base ?p)
    add (Robot ?r Busy) (Robot ?r Site ?s + 1 Done ?p) (Fault ?r)
    delay (Time ?r op)
  })")}});
  REQUIRE(c.kinds().empty());
  const auto& rule = c.result.checked->rules.at(0);
  CHECK(rule.body.patterns.size() == 4);  // three written, one from the delay lookup
  CHECK(rule.body.patterns[2].negated);
  CHECK(rule.body.patterns[3].from_delay);
  CHECK(rule.deletes == std::vector<std::uint32_t>{0, 1});
  CHECK(rule.body.tests.size() == 1);
  CHECK(rule.delay.kind == fas::sema::Delay::Kind::Expr);
  // ?s is declared int by the state it is bound in.
  auto s = std::find_if(rule.body.vars.begin(), rule.body.vars.end(), [](auto& v) { return v.name == "s"; });
  REQUIRE(s != rule.body.vars.end());
  CHECK(s->type == fas::sema::Type::Int);
}

TEST_CASE("the checker goes on after an error and reports every one") {
  auto k = kinds_of(cell(R"(rule r {
    pre (Robot ?r Ready) (Robot ?r Site ?s Base ?p)
    delete (Robot ?x Ready)
    add (Robot ?q Busy) (Robot ?r Site Base ?p)
    action (Go ?_)
    priority 0
    delay -2
  }
  rule r { pre (Robot ?r Ready) add (Fault ?r) }
  )"));
  CHECK(k == K{"unbound-variable", "unbound-variable", "arity-mismatch", "misplaced-wildcard",
               "priority-out-of-range", "negative-delay", "duplicate-name"});
}

TEST_CASE("a not pattern binds nothing outside itself") {
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) not (Fault ?x) add (Fault ?x) }")) ==
        K{"unbound-variable"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) not (Fault ?x) ?x == A add (Fault ?r) }")) ==
        K{"unbound-variable"});
}

TEST_CASE("the order of preconditions does not matter for binding") {
  // Bound by the pattern written after them: only a warning, for the state nothing uses.
  CHECK(kinds_of(cell("rule r { pre ?s > 0 not (Fault ?r) (Robot ?r Site ?s Base ?p) add (Fault ?r) }")) ==
        K{"unused-state"});
  Compilation c(Files{{"m.fas", cell("rule r { pre ?s > 0 not (Fault ?r) (Robot ?r Site ?s Base ?p) add (Robot ?r Ready) (Robot ?r Busy) }")}});
  CHECK(c.kinds().empty());
}

TEST_CASE("types: arithmetic takes numbers, ordering compares numbers, slots keep their type") {
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Site ?s ?k ?p) add (Robot ?r Site ?k + 1 Base 1) }")) ==
        K{"type-mismatch"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Site ?s ?k ?p) ?k < 3 add (Robot ?r Busy) }")) ==
        K{"type-mismatch"});
  // An untyped slot's variable may hold anything: arithmetic on it is checked when it runs.
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) ?r < 3 add (Robot ?r Busy) (Fault ?r) }")).empty());
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Site ?s Base ?p) add (Robot ?r Site 1.5 Base ?p) }")) ==
        K{"type-mismatch"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Site ?s Base ?p) add (Robot ?r Site ?s % 2 Base ?p) (Robot ?r Ready) (Robot ?r Busy) (Fault ?r) }")).empty());
}

TEST_CASE("constant expressions fold, and their errors are caught before a run") {
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) add (Robot ?r Busy) delay 10 / (5 - 5) }")) ==
        K{"division-by-zero"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) add (Robot ?r Busy) delay 9223372036854775807 + 1 }")) ==
        K{"number-out-of-range"});
  Compilation c(Files{{"m.fas", cell("rule r { pre (Robot ?r Ready) add (Robot ?r Busy) (Fault ?r) delay 2 * 1.5 + 1 }")}});
  REQUIRE(c.kinds().empty());
  CHECK(c.result.checked->rules[0].delay.fixed.mean() == 4.0);
}

TEST_CASE("delays and periods: distributions with a plan value, and what is refused") {
  Compilation c(Files{{"m.fas", cell(R"(rule r { pre (Robot ?r Ready) add (Robot ?r Busy) (Fault ?r) delay triangular(1, 2, 6) plan 2.5 }
    rule tick { pre (Robot ?r Busy) add (Robot ?r Ready) unconditional every exponential(4) })")}});
  REQUIRE(c.kinds().empty());
  const auto& p = *c.result.checked;
  CHECK(p.rules[0].delay.fixed.kind == fas::DistributionKind::Triangular);
  CHECK(p.rules[0].delay.plan == 2.5);
  CHECK(p.rules[1].unconditional);
  CHECK(p.rules[1].period.mean() == 4);
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) add (Robot ?r Busy) delay uniform(?r, 2) }")) ==
        K{"invalid-distribution"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) add (Robot ?r Busy) delay 1 + uniform(1, 2) }")) ==
        K{"invalid-distribution"});
  CHECK(kinds_of(cell("rule r { add (Robot A Busy) unconditional every (Time A op) }")) ==
        K{"invalid-period"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) add (Robot ?r Busy) delay (Time ?r missing_field extra) }")) ==
        K{"arity-mismatch"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) add (Robot ?r Busy) delay (Time ?x op) }")) ==
        K{"unbound-variable"});
}

TEST_CASE("a delete must repeat a positive pattern exactly, or name a fact variable") {
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Site ?s Base ?_) delete (Robot ?r Site ?s Base ?p) add (Fault ?r) }")) ==
        K{"unbound-variable"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) not (Fault ?r) delete (Fault ?r) add (Fault ?r) }")) ==
        K{"delete-unmatched"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) delete ?r add (Fault ?r) }")) ==
        K{"fact-variable-misuse"});
  CHECK(kinds_of(cell("rule r { pre (Robot ?r Ready) delete ?g add (Fault ?r) }")) ==
        K{"unbound-variable"});
}

TEST_CASE("priorities are checked against the declared number of levels") {
  CHECK(kinds_of(cell("priorities 3; rule r { pre (Robot ?r Ready) add (Robot ?r Busy) (Fault ?r) priority 3 }")).empty());
  CHECK(kinds_of(cell("priorities 3; rule r { pre (Robot ?r Ready) add (Robot ?r Busy) (Fault ?r) priority 4 }")) ==
        K{"priority-out-of-range"});
  CHECK(kinds_of(cell("priorities 0;")) == K{"priority-out-of-range"});
}

TEST_CASE("a goal holds patterns and tests; one goal per rule set") {
  Compilation c(Files{{"m.fas", cell("goal (Robot A Site ?s Done ?p) ?s >= 1 rule r { pre (Robot ?r Ready) add (Robot ?r Busy) (Fault ?r) }")}});
  REQUIRE(c.kinds().empty());
  CHECK(c.result.checked->goal->body.patterns.size() == 1);
  CHECK(c.result.checked->goal->body.tests.size() == 1);
  CHECK(kinds_of(cell("goal (Robot A Site ?s Done ?p) ?q > 1")) == K{"unbound-variable"});
}

TEST_CASE("graphs are checked inside a rule set, and two graphs cannot share a name") {
  Compilation c(Files{{"main.fas", "import \"a.aog\"; import \"b.aog\";"},
                 {"a.aog", "graph P { parts { A B } op o x P <- A B; }"},
                 {"b.aog", "graph P { parts { C D } op o x P <- C D; }"}});
  CHECK(c.kinds() == K{"duplicate-name"});
}

