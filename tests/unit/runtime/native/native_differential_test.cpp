// The native back end against the RETE interpreter: random rule sets (those of the RETE
// differential test, with right-hand sides and `not`s the generated code answers by ordered
// extremes) are generated as C++, compiled together into one module, and each is then driven
// with random asserts and retracts beside the interpreter; after every single delta the agendas
// (every activation, in order) and the goal's matches must be the same, and so must every
// activation's firing (adds, actions, delay, or the error), computed by the generated code and by
// the interpreter. The same rule sets then go the way a search goes, in three environments
// (the module, the interpreter, the naive matcher): firings, undos, time moving on; and they run
// in chain mode both ways. And a module is refused, with a message, for a rule set it was not
// made for and when it is stale.
#include <dlfcn.h>

#include <doctest/doctest.h>

#include "detail/artifact.h"
#include "detail/run_error.h"
#include "engine/chain_session.h"
#include "engine/environment.h"
#include "engine/firing.h"
#include "match/rete_matcher.h"
#include "native/build_native.h"
#include "native/emit_native.h"
#include "native/native_matcher.h"
#include "native/native_module.h"
#include "runtime/match/random_rule_sets.h"
#include "runtime/native/native_batch.h"
#include "test_support.h"

using namespace fas;

namespace {

constexpr unsigned kRuleSets = 60;

// The rule sets' seeds: kRuleSets of them, or a campaign's.
const test::Seeds& seeds() {
  static const test::Seeds s = test::Seeds::from_environment();
  return s;
}
unsigned rule_sets() { return seeds().count(kRuleSets); }

// The generator of the RETE differential test's rule sets, with right-hand sides (deletes among
// them), `not`s with one ordering test, and decimals among the facts' values.
test::Generator generator(unsigned seed) {
  test::Generator gen = test::Generator::for_seed(seed);
  gen.rhs = true;
  gen.deletes = true;
  gen.ordered_nots = true;
  gen.values.push_back("1.5");
  return gen;
}

// Every rule set generated, then compiled as one source (a unity build: one compiler run).
test::NativeBatch build_batch() {
  std::vector<CompiledRules> rules;
  for (unsigned nth = 1; nth <= rule_sets(); ++nth) {
    test::Generator gen = generator(seeds().seed(nth));
    std::string errors;
    auto compiled = test::compile_text(gen.rule_set(), &errors);
    REQUIRE_MESSAGE(compiled, errors);
    rules.push_back(std::move(*compiled));
  }
  return test::build_native_batch(std::move(rules), "r");
}

// A firing's adds, actions and delay as text, or the error it stops with.
std::string firing_text(const CompiledRules& rs, const WorkingMemory& wm, const Activation& a) {
  EvaluatedFiring e;
  try {
    evaluate_firing(rs, wm, a, e);
  } catch (const RunError& err) {
    return std::string("error: ") + err.what();
  }
  std::string out;
  for (const auto* tuples : {&e.adds, &e.actions}) {
    for (const auto& t : *tuples) {
      out += "(";
      for (const Value& v : t) out += " " + v.to_string(rs.symbols);
      out += " )";
    }
    out += " |";
  }
  return out + " delay " + e.delay.text();
}

// Whether the module's generated code computes `a`'s firing (it gives up at an expression that
// cannot be computed).
bool evaluates_natively(const CompiledRules& rs, const WorkingMemory& wm, const Activation& a) {
  std::vector<Value> out(rhs_fields(rs.rule(a.rule)), Value::integer(0));
  Value delay = Value::integer(0);
  return rs.native->evaluate(a, wm, out, delay);
}

const test::NativeBatch& batch() {
  static const test::NativeBatch b = build_batch();
  return b;
}

// The batch's nth rule set with every symbol its random facts can hold interned, so that copies
// of it (one for each matcher) share one symbol table; and its generator, past the rule set,
// to make those facts.
std::pair<CompiledRules, test::Generator> with_fact_symbols(unsigned nth) {
  CompiledRules rs = batch().rules[nth - 1];
  test::Generator gen = generator(seeds().seed(nth));
  (void)gen.rule_set();  // the same stream as when it was generated
  for (const std::string& v : gen.values) (void)rs.symbols.intern(v);
  for (int p = 0; p < gen.preds; ++p) (void)rs.symbols.intern(fmt::format("P{}", p));
  return {std::move(rs), std::move(gen)};
}

// A chain session's next firing as text (its time, rule, facts, actions and delay), "done" when
// nothing is left, or the error it stops with.
std::string chain_step(ChainSession& s) {
  try {
    std::optional<ChainFiring> f = s.step();
    if (!f) return "done";
    std::string out = fmt::format("{} r{}", f->time.text(), f->rule.value);
    for (FactId id : f->facts) out += id.valid() ? fmt::format(" {}", id.value) : std::string(" -");
    for (const auto& action : f->actions)
      for (const Value& v : action) out += " " + v.to_string(s.rules().symbols);
    return out + " delay " + f->delay.text();
  } catch (const RunError& e) {
    return std::string("error: ") + e.what();
  }
}

}  // namespace

TEST_CASE("native modules and the RETE interpreter agree after every delta on random rule sets") {
  const test::NativeBatch& b = batch();
  int checked = 0, activations_seen = 0, goal_seen = 0, firings_seen = 0, firing_errors = 0;
  // The `not`s answered by ordered extremes, in the generated code.
  // And the alphas of one field-0 constant picked by a switch on another field's (beside some
  // of them that test no constant there).
  int lookups = 0, memos = 0, second_switches = 0, beside = 0;
  auto count = [](const std::string& code, const char* what) {
    int n = 0;
    for (std::size_t at = code.find(what); at != std::string::npos; at = code.find(what, at + 1)) ++n;
    return n;
  };
  for (const CompiledRules& rs : b.rules) {
    std::string code = emit_native(rs, save_rule_set(rs, {}), "x").files[0].text;
    lookups += count(code, "an ordered lookup");
    memos += count(code, "memo_add(m, ");
    second_switches += count(code, "// by field ");
    beside += count(code, "const std::uint32_t first = n;");
  }
  MESSAGE("ordered lookups " << lookups << ", memo seeds " << memos << ", second-field switches " << second_switches << " (" << beside
                             << " beside other alphas)");
  if (!seeds().campaign()) {
    CHECK(lookups > 30);
    CHECK(memos > 30);
    CHECK(second_switches > 30);
    CHECK(beside > 10);
  }
  for (unsigned nth = 1; nth <= rule_sets(); ++nth) {
    const unsigned seed = seeds().seed(nth);
    auto [rs, gen] = with_fact_symbols(nth);
    WorkingMemory wm;
    Agenda rete_agenda(wm), native_agenda(wm);
    ReteMatcher rete(rs, wm, rete_agenda);
    NativeMatcher native(rs, wm, native_agenda);
    auto compare = [&](int step) {
      std::string want, got;
      for (Agenda::Handle h : rete_agenda.ordered()) want += test::describe(rs, rete_agenda.get(h)) + "\n";
      for (Agenda::Handle h : native_agenda.ordered()) got += test::describe(rs, native_agenda.get(h)) + "\n";
      INFO("seed " << seed << " step " << step);
      REQUIRE(got == want);
      REQUIRE(native.goal_matches() == rete.goal_matches());
      // Each activation's firing, from the generated code and from the interpreter: the same
      // adds, actions and delay, or the same error.
      auto module = rs.native;
      for (Agenda::Handle h : rete_agenda.ordered()) {
        const Activation& a = rete_agenda.get(h);
        std::string by_native = firing_text(rs, wm, a);
        rs.native = nullptr;
        std::string by_interpreter = firing_text(rs, wm, a);
        rs.native = module;
        INFO(test::describe(rs, a));
        REQUIRE(by_native == by_interpreter);
        firings_seen += 1;
        firing_errors += by_native.starts_with("error");
        // The generated code computed it (it gives up only where the interpreter fails too), so
        // the firings without an error (more than 500, below) all came from the generated code.
        bool generated = evaluates_natively(rs, wm, a);
        if (!generated) REQUIRE(by_interpreter.starts_with("error"));
      }
      activations_seen += static_cast<int>(rete_agenda.size());
      goal_seen += rete.goal_matches() > 0;
      ++checked;
    };
    compare(-1);
    for (int step = 0; step < 40; ++step) {
      gen.delta(
          wm, rs.symbols,
          [&](FactId f) {
            rete.on_insert(f);
            native.on_insert(f);
          },
          [&](FactId f) {
            rete.on_erase(f);
            native.on_erase(f);
          });
      compare(step);
    }
    for (FactId f : wm.by_tag()) {
      rete.on_erase(f);
      native.on_erase(f);
      wm.erase(f);
    }
    compare(99);
  }
  CHECK(checked == static_cast<int>(rule_sets()) * 42);
  if (seeds().campaign()) return;
  CHECK(activations_seen > 1000);
  CHECK(goal_seen > 50);
  CHECK(firings_seen > 1000);
  CHECK(firing_errors > 50);
  CHECK(firings_seen - firing_errors > 500);
}

TEST_CASE("a native module is refused for another rule set, and when it is stale") {
  const test::NativeBatch& b = batch();
  const CompiledRules& mine = b.rules[0];
  const CompiledRules& other = b.rules[1];
  // Another rule set's network.
  try {
    with_native(other, mine.native);
    FAIL("another rule set's module was taken");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("generated for another rule set") != std::string::npos);
  }
  // A module from another interface version, or another fasc.
  fasc_native_module api = mine.native->api();
  api.abi = FASC_NATIVE_ABI + 1;
  CHECK_THROWS_WITH_AS(NativeModule::linked(&api, "m"), doctest::Contains("interface version"), Error);
  api = mine.native->api();
  api.runtime_version = "0.0.1";
  CHECK_THROWS_WITH_AS(NativeModule::linked(&api, "m"), doctest::Contains("generated by fasc 0.0.1"), Error);
  api = mine.native->api();
  api.support_hash ^= 1;
  CHECK_THROWS_WITH_AS(NativeModule::linked(&api, "m"), doctest::Contains("for another runtime"), Error);
  // One version on both sides: the message names the two runtimes' code hashes, not the version twice.
  const std::string named = fmt::format("its runtime code (hash {:016x}) is not this one's", api.support_hash);
  CHECK_THROWS_WITH_AS(NativeModule::linked(&api, "m"), doctest::Contains(named.c_str()), Error);
  api = mine.native->api();
  api.insert = nullptr;
  CHECK_THROWS_WITH_AS(NativeModule::linked(&api, "m"), doctest::Contains("incomplete"), Error);
  CHECK_THROWS_WITH_AS(NativeModule::linked(nullptr, "m"), doctest::Contains("no module"), Error);
  // The module's own rule set loads from it, the module attached.
  auto rules = mine.native->rules();
  CHECK(rules->native == mine.native);
  CHECK(native_network_hash(*rules) == native_network_hash(mine));
}

// The path a search takes, on the random rule sets: four environments, matching through the
// module keeping its matches (with its undo log), the module recomputing its joins at each ask,
// the RETE interpreter and the naive matcher, take the same random walk (fire an activation, with
// its deletes, adds and delays; undo back to an earlier mark; move time on; a host asserting a
// random fact or retracting one). After every step the four agendas must be the same, in order,
// and the goal's truth, the time and the state hash too. A firing whose arithmetic fails must
// fail in all four and change nothing.
TEST_CASE("native (kept and recomputed), RETE and naive environments agree along random walks on random rule sets") {
  int steps = 0, fired = 0, failed = 0, deleted = 0, undone = 0, advanced = 0, retracted = 0, asserted = 0, nonempty = 0;
  for (unsigned nth = 1; nth <= rule_sets(); ++nth) {
    const unsigned seed = seeds().seed(nth);
    auto [native, gen] = with_fact_symbols(nth);
    CompiledRules interpreted = native;
    interpreted.native = nullptr;
    SymbolTable symbols = native.symbols;  // what the random facts intern into: nothing new
    std::mt19937 rng(seed);
    Environment a(native, MatchKind::Incremental), c(native, MatchKind::Recompute), r(interpreted, MatchKind::Incremental),
        z(interpreted, MatchKind::Naive);
    Environment* all[] = {&a, &c, &r, &z};
    constexpr int kEnvs = 4, kNaive = 3;
    std::vector<Environment::Mark> marks;
    for (int step = 0; step < 200; ++step) {
      auto text = [&](const Environment& env) {
        std::vector<Activation> acts;
        env.activations(acts);
        std::string out = fmt::format("time {} hash {:x}{}\n", env.time().text(), env.hash(), env.goal_holds() ? " goal" : "");
        for (const Activation& act : acts) out += test::describe(interpreted, act) + "\n";
        return out;
      };
      std::string want = text(z);
      CAPTURE(seed);
      CAPTURE(step);
      REQUIRE(text(r) == want);
      REQUIRE(text(a) == want);
      REQUIRE(text(c) == want);
      ++steps;
      std::vector<Activation> acts[kEnvs];
      for (int e = 0; e < kEnvs; ++e) all[e]->activations(acts[e]);
      nonempty += !acts[kNaive].empty();
      // With no activation, mostly a fact asserted; else mostly a firing, as a search goes.
      unsigned roll = rng() % 100;
      if (acts[kNaive].empty()) roll = roll < 60 ? 99 : roll < 75 ? 80 : roll < 90 ? 60 : 90;
      if (z.pending() && rng() % 100 < 15) roll = 75;  // time moves on where something is due
      if (roll < 55) {
        std::size_t k = rng() % acts[kNaive].size();
        marks.push_back(z.mark());
        int errors = 0;
        for (int e = 0; e < kEnvs; ++e) {
          EvaluatedFiring out;
          try {
            all[e]->fire(acts[e][k], out);
          } catch (const RunError&) {
            ++errors;
          }
        }
        REQUIRE((errors == 0 || errors == kEnvs));
        if (errors) {
          ++failed;
          for (Environment* env : all) REQUIRE(env->mark() == marks.back());  // nothing changed
          marks.pop_back();
        } else {
          ++fired;
          deleted += !interpreted.rule(acts[kNaive][k].rule).deletes.empty();
        }
      } else if (roll < 70 && !marks.empty()) {
        std::size_t k = roll < 66 ? marks.size() - 1 : rng() % marks.size();
        for (Environment* env : all) env->undo(marks[k]);
        marks.resize(k);
        ++undone;
      } else if (roll < 80) {
        marks.push_back(z.mark());
        bool moved = z.advance();
        REQUIRE(r.advance() == moved);
        REQUIRE(a.advance() == moved);
        REQUIRE(c.advance() == moved);
        advanced += moved;
      } else if (roll < 87 && z.facts().size() > 0) {
        std::vector<FactId> ids = z.facts().by_tag();
        FactId f = ids[rng() % ids.size()];
        marks.push_back(z.mark());
        for (Environment* env : all) REQUIRE(env->retract_fact(f));  // the same ids in all four
        ++retracted;
      } else {
        std::vector<Value> fields = gen.fact(symbols);
        marks.push_back(z.mark());
        bool in = z.assert_fact(fields).inserted;
        REQUIRE(r.assert_fact(fields).inserted == in);
        REQUIRE(a.assert_fact(fields).inserted == in);
        REQUIRE(c.assert_fact(fields).inserted == in);
        asserted += in;
      }
    }
  }
  MESSAGE("steps " << steps << ", fired " << fired << " (deleting " << deleted << "), failed " << failed << ", undone " << undone
                   << ", advanced " << advanced << ", retracted " << retracted << ", asserted " << asserted << ", with activations "
                   << nonempty);
  CHECK(steps == static_cast<int>(rule_sets()) * 200);
  if (seeds().campaign()) return;
  CHECK(fired > 600);
  CHECK(deleted > 100);
  CHECK(failed > 400);
  CHECK(undone > 800);
  CHECK(advanced > 60);
  CHECK(retracted > 600);
  CHECK(asserted > 2000);
  CHECK(nonempty > steps / 4);
}

// Chain runs on the random rule sets: from the same random facts, a session matching through the
// module and one through the interpreter fire the same activations, in order, at the same times,
// with the same actions, and stop alike (nothing left, or the same error).
TEST_CASE("native and interpreted chain runs fire alike on random rule sets") {
  int runs = 0, firings = 0, errors = 0, advanced = 0;
  for (unsigned nth = 1; nth <= rule_sets(); ++nth) {
    const unsigned seed = seeds().seed(nth);
    auto [rules, gen] = with_fact_symbols(nth);
    auto native = std::make_shared<CompiledRules>(std::move(rules));
    auto interpreted = std::make_shared<CompiledRules>(*native);
    interpreted->native = nullptr;
    SymbolTable symbols = native->symbols;
    for (int run = 0; run < 5; ++run) {
      ChainSession a(native), z(interpreted);
      for (int k = 0; k < 8 + gen.pick(12); ++k) {
        std::vector<Value> fields = gen.fact(symbols);
        REQUIRE(a.assert_fact(fields).inserted == z.assert_fact(fields).inserted);
      }
      ++runs;
      for (int step = 0; step < 60; ++step) {
        CAPTURE(seed);
        CAPTURE(run);
        CAPTURE(step);
        Time before = z.time();
        std::string want = chain_step(z);
        REQUIRE(chain_step(a) == want);
        REQUIRE(a.goal_holds() == z.goal_holds());
        if (want == "done" || want.starts_with("error")) {
          errors += want.starts_with("error");
          break;
        }
        ++firings;
        advanced += z.time() > before;
      }
    }
  }
  MESSAGE("runs " << runs << ", firings " << firings << " (" << advanced << " after time moved on), stopped by an error " << errors);
  CHECK(runs == static_cast<int>(rule_sets()) * 5);
  if (seeds().campaign()) return;
  CHECK(firings > 300);
  CHECK(errors > 30);
  CHECK(advanced >= 3);  // few: a delay computed from random facts mostly fails
}
