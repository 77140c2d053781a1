// The native back end against the RETE interpreter on the examples' own rule sets: three
// environments, two matching through the rule set's native module (one keeping its matches with
// its undo log, one recomputing its joins at each ask, as a search does by default) and one
// through the interpreter, take the same random walk (fire an activation, undo back to an earlier
// mark, move time on, a host retracting a fact or asserting one again), and after every step
// their agendas must be the same, activation for activation in order, and so must the goal's
// truth. This is
// the path a search takes (firings and their undoing, in any order), where the random rule sets
// of the differential test are driven by single asserts and retracts.
#include <doctest/doctest.h>

#include <random>

#include "engine/environment.h"
#include "runtime/match/random_rule_sets.h"
#include "runtime/native/native_batch.h"
#include "test_support.h"

using namespace fas;

namespace {

struct Example {
  std::vector<std::string> files;
  std::size_t facts_inputs = 0;
};

std::vector<Example> examples() {
  std::vector<Example> out;
  for (const char* cell : {"flashlight", "pump-flashlight", "pump-gearbox", "three-products", "valve-gearbox", "valve-pump"})
    out.push_back({{fmt::format("examples/two-robot-cell/instances/{}.fas", cell)}});
  out.push_back({{"examples/workstation/workstation.fas", "examples/workstation/orders/SHRC.fas"}, 1});
  out.push_back({{"examples/base-cylinder/base_cylinder.fas"}});
  out.push_back({{"examples/cell-throughput/cell.fas", "examples/cell-throughput/data/cell_2_3.fas"}, 1});
  out.push_back({{"examples/manners/manners.fas", "examples/manners/data/manners_16.fas"}, 1});
  out.push_back({{"examples/waltz/waltz.fas", "examples/waltz/data/waltz_1.fas"}, 1});
  return out;
}

std::string agenda_text(const CompiledRules& rs, const Environment& env) {
  std::vector<Activation> acts;
  env.activations(acts);
  std::string out;
  for (const Activation& a : acts) out += test::describe(rs, a) + "\n";
  return out + (env.goal_holds() ? "goal\n" : "");
}

}  // namespace

TEST_CASE("native modules and the RETE interpreter agree along random walks through the examples") {
  std::vector<CompiledRules> rules;
  for (const Example& e : examples()) {
    LoadOptions o;
    o.facts_inputs = e.facts_inputs;
    rules.push_back(test::compile_files(e.files, o));
  }
  std::vector<CompiledRules> interpreted = rules;
  test::NativeBatch b = test::build_native_batch(std::move(rules), "walk");
  const test::Seeds seeds = test::Seeds::from_environment();
  int steps = 0, fired = 0, undone = 0, advanced = 0, retracted = 0, asserted = 0, nonempty = 0;
  for (std::size_t i = 0; i < b.rules.size(); ++i) {
    const CompiledRules& native = b.rules[i];
    const CompiledRules& plain = interpreted[i];
    REQUIRE(native.native);
    for (unsigned walk : seeds.of(20)) {
      std::mt19937 rng(static_cast<unsigned>(i * 100 + walk));
      Environment a(native, MatchKind::Incremental), c(native, MatchKind::Recompute), z(plain, MatchKind::Incremental);
      std::vector<Environment::Mark> marks;
      std::vector<std::vector<Value>> gone;  // facts a host retracted, to assert again
      for (int step = 0; step < 300; ++step) {
        std::string want = agenda_text(plain, z);
        CAPTURE(i);
        CAPTURE(walk);
        CAPTURE(step);
        REQUIRE(agenda_text(native, a) == want);
        REQUIRE(agenda_text(native, c) == want);
        ++steps;
        std::vector<Activation> na, ca, za;
        a.activations(na);
        c.activations(ca);
        z.activations(za);
        nonempty += !za.empty();
        unsigned r = rng() % 100;
        if (r < 60 && !za.empty()) {
          std::size_t k = rng() % za.size();
          marks.push_back(z.mark());
          REQUIRE(a.mark() == marks.back());
          REQUIRE(c.mark() == marks.back());
          EvaluatedFiring ea, ec, ez;
          a.fire(na[k], ea);
          c.fire(ca[k], ec);
          z.fire(za[k], ez);
          ++fired;
        } else if (r < 80 && !marks.empty()) {
          // Mostly one step back, as a search backtracks; now and then further.
          std::size_t k = r < 75 ? marks.size() - 1 : rng() % marks.size();
          a.undo(marks[k]);
          c.undo(marks[k]);
          z.undo(marks[k]);
          marks.resize(k);
          ++undone;
        } else if (r < 90) {
          marks.push_back(z.mark());
          bool moved = z.advance();
          REQUIRE(a.advance() == moved);
          REQUIRE(c.advance() == moved);
          advanced += moved;
        } else if (r < 95 && z.facts().size() > 0) {
          // A host's fact out (a part taken away): the same fact in all three, by its fields.
          std::vector<FactId> ids = z.facts().by_tag();
          FactId f = ids[rng() % ids.size()];
          std::span<const Value> fields = z.facts().fields(f);
          FactId g = a.facts().find(fields), h = c.facts().find(fields);
          REQUIRE(g.valid());
          REQUIRE(h.valid());
          gone.emplace_back(fields.begin(), fields.end());
          marks.push_back(z.mark());
          REQUIRE(a.retract_fact(g));
          REQUIRE(c.retract_fact(h));
          REQUIRE(z.retract_fact(f));
          ++retracted;
        } else if (!gone.empty()) {
          std::vector<Value> fields = gone.back();
          gone.pop_back();
          marks.push_back(z.mark());
          bool in = z.assert_fact(fields).inserted;
          REQUIRE(a.assert_fact(fields).inserted == in);
          REQUIRE(c.assert_fact(fields).inserted == in);
          asserted += in;
        }
      }
    }
  }
  MESSAGE("steps " << steps << ", fired " << fired << ", undone " << undone << ", advanced " << advanced << ", retracted "
                   << retracted << ", asserted " << asserted);
  if (seeds.campaign()) return;
  CHECK(fired > 2000);
  CHECK(undone > 500);
  CHECK(advanced > 300);
  CHECK(retracted > 100);
  CHECK(asserted > 50);
  CHECK(nonempty > steps / 2);
}
