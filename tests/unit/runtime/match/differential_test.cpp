// The RETE matcher against the naive one (seed 000's Algorithms 1 and 2) on seeded random rule
// sets and random sequences of asserts and retracts: after every single delta the agenda (every
// activation, in order) and the goal's matches must be the same. A second RETE fills a Flat
// agenda (the search's, ordered when read) from the same deltas: its order and best must be the
// Ordered one's.
#include <doctest/doctest.h>

#include "match/naive_matcher.h"
#include "match/rete_matcher.h"
#include "runtime/match/random_rule_sets.h"
#include "test_support.h"

using namespace fas;

using test::Generator;
using test::describe;

TEST_CASE("RETE and naive matching agree after every delta on 1000 random rule sets") {
  const test::Seeds seeds = test::Seeds::from_environment();
  int checked = 0, activations_seen = 0, not_blocks = 0, shared = 0, split = 0;
  for (unsigned seed : seeds.of(1000)) {
    Generator gen = Generator::for_seed(seed);
    // Half the sets with `not`s over an ordering alone (`not { (P1 ?_ ?o) ?o > ?v0 }`), which
    // put one fact in the alphas of two `not`s of a chain more often.
    gen.ordered_nots = seed % 2 == 1;
    std::string text = gen.rule_set();
    not_blocks += text.find("not {") != std::string::npos;
    std::string errors;
    auto compiled = test::compile_text(text, &errors);
    INFO("seed " << seed << "\n" << text << errors);
    REQUIRE(compiled);
    CompiledRules& rs = *compiled;
    for (const BetaNode& n : rs.nodes) shared += n.kind != NodeKind::Terminal && n.children.size() > 1;
    WorkingMemory wm;
    Agenda agenda(wm), flat(wm, Agenda::Kind::Flat);
    ReteMatcher rete(rs, wm, agenda), rete_flat(rs, wm, flat);
    split += static_cast<int>(rete.split_groups());
    NaiveMatcher naive(rs);
    // Long enough for a fact to block a match twice over and go (40 steps never did).
    for (int step = 0; step < 150; ++step) {
      gen.delta(
          wm, rs.symbols,
          [&](FactId f) {
            rete.on_insert(f);
            rete_flat.on_insert(f);
          },
          [&](FactId f) {
            rete.on_erase(f);
            rete_flat.on_erase(f);
          });
      std::vector<Activation> want = naive.activations(wm);
      std::vector<Agenda::Handle> got = agenda.ordered();
      std::string want_text, got_text, flat_text;
      for (const Activation& a : want) want_text += describe(rs, a) + "\n";
      for (Agenda::Handle h : got) got_text += describe(rs, agenda.get(h)) + "\n";
      flat.for_each_ordered([&](Agenda::Handle h) { flat_text += describe(rs, flat.get(h)) + "\n"; });
      INFO("step " << step);
      REQUIRE(got_text == want_text);
      REQUIRE(flat_text == want_text);
      REQUIRE(flat.size() == agenda.size());
      if (!agenda.empty()) REQUIRE(describe(rs, flat.get(*flat.best())) == describe(rs, agenda.get(*agenda.best())));
      REQUIRE(rete.goal_matches() == naive.goal_matches(wm));
      activations_seen += static_cast<int>(want.size());
      ++checked;
    }
    // Retracting everything leaves no match and no token but the root's.
    for (FactId f : wm.by_tag()) {
      rete.on_erase(f);
      rete_flat.on_erase(f);
      wm.erase(f);
    }
    CHECK(agenda.empty());
    CHECK(flat.empty());
    CHECK(rete.token_count() == 1);
    CHECK(rete.goal_matches() == naive.goal_matches(wm));
  }
  CHECK(checked == static_cast<int>(seeds.count(1000)) * 150);
  // The sets are not trivially empty, and they hold what they claim to test.
  MESSAGE("activations " << activations_seen << ", with not { } " << not_blocks << ", shared " << shared << ", split " << split);
  if (seeds.campaign()) return;
  CHECK(activations_seen > 10000);
  CHECK(not_blocks > 100);
  CHECK(shared > 200);
  CHECK(split > 50);
}

TEST_CASE("the join order the compiler chooses and the written one: the same agenda after every delta") {
  const test::Seeds seeds = test::Seeds::from_environment();
  int reordered = 0, checked = 0;
  for (unsigned seed : seeds.of(600)) {
    Generator gen = Generator::for_seed(seed);
    std::string text = gen.rule_set();
    // Initial facts, so that the optimiser has sizes to go by (and some shapes are static).
    std::string init = "init {";
    Generator facts = gen;  // its arities, another stream
    facts.rng.seed(seed + 7919);
    SymbolTable scratch;
    for (int i = 0; i < 10 + gen.pick(40); ++i) {
      std::vector<Value> f = facts.fact(scratch);
      init += " (" + std::string(scratch.text(f[0].as_symbol()));
      for (std::size_t k = 1; k < f.size(); ++k) init += " " + f[k].to_string(scratch);
      init += ")";
    }
    text += init + " }\n";
    std::string errors;
    auto opt = test::compile_text(text, &errors, ir::JoinOrder::Optimised);
    auto as_written = test::compile_text(text, &errors, ir::JoinOrder::Written);
    INFO("seed " << seed << "\n" << text << errors);
    REQUIRE(opt);
    REQUIRE(as_written);
    for (std::size_t r = 0; r < opt->rules.size(); ++r)
      reordered += opt->rules[r].pattern_level != as_written->rules[r].pattern_level;
    WorkingMemory wm_a, wm_b;
    Agenda agenda_a(wm_a), agenda_b(wm_b);
    ReteMatcher a(*opt, wm_a, agenda_a), b(*as_written, wm_b, agenda_b);
    auto insert_both = [&](std::span<const Value> f) {
      auto ra = wm_a.insert(f), rb = wm_b.insert(f);
      if (ra.inserted) a.on_insert(ra.id);
      if (rb.inserted) b.on_insert(rb.id);
    };
    for (const auto& f : opt->init) insert_both(f);
    for (int step = 0; step < 30; ++step) {
      bool retract = wm_a.size() > 0 && (gen.chance(35) || wm_a.size() > 14);
      if (retract) {
        auto live = wm_a.by_tag();
        FactId f = live[static_cast<std::size_t>(gen.pick(static_cast<int>(live.size())))];
        FactId g = wm_b.find(wm_a.fields(f));
        REQUIRE(g.valid());
        a.on_erase(f);
        wm_a.erase(f);
        b.on_erase(g);
        wm_b.erase(g);
      } else {
        insert_both(gen.fact(opt->symbols));
      }
      std::string got_a, got_b;
      for (Agenda::Handle h : agenda_a.ordered()) got_a += describe(*opt, agenda_a.get(h), true) + "\n";
      for (Agenda::Handle h : agenda_b.ordered()) got_b += describe(*as_written, agenda_b.get(h), true) + "\n";
      INFO("step " << step);
      REQUIRE(got_a == got_b);
      REQUIRE(a.goal_matches() == b.goal_matches());
      ++checked;
    }
  }
  CHECK(checked == static_cast<int>(seeds.count(600)) * 30);
  if (!seeds.campaign()) CHECK(reordered > 60);  // rules whose network order is not the written one
}

// A fact in two alpha memories that feed two `not`s of one rule: `(B 1 7)` blocks both `not (B 1
// ?x)` and `not { (B ?_ ?o) ?o > 5 }`, and `(B 2 9)` the second alone. When `(B 1 7)` goes, the
// first `not`'s match goes on and makes the second's anew, counting `(B 2 9)` alone; that match
// must stay blocked, not be counted out of `(B 1 7)` a second time. (Found by the native
// differential test with more seeds: RETE let the match through, the naive matcher and the
// native module did not.) Both orders of the two `not`s, and the erase in either order.
TEST_CASE("a fact leaving two `not`s of one chain unblocks each of them once") {
  for (const char* nots : {"not (B 1 ?x) not { (B ?_ ?o) ?o > 5 }", "not { (B ?_ ?o) ?o > 5 } not (B 1 ?x)"}) {
    for (bool first_goes_first : {true, false}) {
      std::string text = fmt::format("states {{ (A ?x) (B ?k ?v) }}\nrule r {{ pre (A ?x) {} }}\n", nots);
      std::string errors;
      auto compiled = test::compile_text(text, &errors);
      INFO(text << errors << "first goes first: " << first_goes_first);
      REQUIRE(compiled);
      CompiledRules& rs = *compiled;
      WorkingMemory wm;
      Agenda agenda(wm);
      ReteMatcher rete(rs, wm, agenda);
      NaiveMatcher naive(rs);
      auto sym = [&](const char* s) { return Value::symbol(rs.symbols.intern(s)); };
      auto insert = [&](std::vector<Value> fields) {
        auto r = wm.insert(fields);
        REQUIRE(r.inserted);
        rete.on_insert(r.id);
        return r.id;
      };
      auto erase = [&](FactId f) {
        rete.on_erase(f);
        wm.erase(f);
      };
      auto agree = [&] {
        std::string want, got;
        for (const Activation& a : naive.activations(wm)) want += describe(rs, a) + "\n";
        for (Agenda::Handle h : agenda.ordered()) got += describe(rs, agenda.get(h)) + "\n";
        CHECK(got == want);
        return want;
      };
      insert({sym("A"), Value::integer(7)});
      FactId both = insert({sym("B"), Value::integer(1), Value::integer(7)});
      FactId second = insert({sym("B"), Value::integer(2), Value::integer(9)});
      CHECK(agree().empty());
      if (first_goes_first) {
        erase(both);
        CHECK(agree().empty());  // still blocked by (B 2 9)
        erase(second);
      } else {
        erase(second);
        CHECK(agree().empty());  // still blocked by (B 1 7), twice
        erase(both);
      }
      CHECK(agree() == "r( 0 - - )\n");
    }
  }
}
