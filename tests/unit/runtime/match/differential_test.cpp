// The RETE matcher against the naive one (seed 000's Algorithms 1 and 2) on seeded random rule
// sets and random sequences of asserts and retracts: after every single delta the agenda (every
// activation, in order) and the goal's matches must be the same.
#include <doctest/doctest.h>

#include <random>

#include <fmt/format.h>

#include "match/naive_matcher.h"
#include "match/rete_matcher.h"
#include "test_support.h"

using namespace fas;

namespace {

struct Generator {
  std::mt19937 rng;
  int preds = 3;
  int max_rules = 5;
  int const_percent = 30;  // of pattern fields
  std::vector<int> arity;
  std::vector<std::string> values{"a", "b", "0", "1", "2"};

  explicit Generator(unsigned seed) : rng(seed) {
    for (int p = 0; p < preds; ++p) arity.push_back(1 + pick(3));
  }
  // The generator of a test's seed: every fifth one makes many rules with many constants, alpha
  // groups large enough to be split on a field.
  static Generator for_seed(unsigned seed) {
    Generator gen(seed);
    if (seed % 5 == 0) {
      gen.max_rules = 40;
      gen.const_percent = 60;
    }
    return gen;
  }
  int pick(int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); }
  bool chance(int percent) { return pick(100) < percent; }
  std::string value() { return values[static_cast<std::size_t>(pick(static_cast<int>(values.size())))]; }

  // A pattern over predicate p: constants, variables (bound ones to join, new ones to bind,
  // repeated ones), wildcards. `bound` grows with what a positive pattern binds.
  std::vector<std::string> locals_used;  // the local variables of the `not` pattern just made

  std::string pattern(int p, std::vector<std::string>& bound, bool negated, int& locals) {
    locals_used.clear();
    std::string out = fmt::format("(P{}", p);
    for (int f = 0; f < arity[static_cast<std::size_t>(p)]; ++f) {
      int r = pick(100);
      if (r < const_percent) {
        out += " " + value();
      } else if (r < const_percent + 55) {
        if (!bound.empty() && chance(60)) {
          out += " " + bound[static_cast<std::size_t>(pick(static_cast<int>(bound.size())))];
        } else if (negated) {
          out += fmt::format(" ?l{}", locals);
          locals_used.push_back(fmt::format("?l{}", locals));
          if (chance(50)) ++locals;
        } else {
          std::string v = fmt::format("?v{}", bound.size());
          bound.push_back(v);
          out += " " + v;
        }
      } else {
        out += " ?_";
      }
    }
    return out + ")";
  }

  std::string conditions(std::vector<std::string>& bound, std::string prefix_text) {
    std::string out = prefix_text;
    int positives = 1 + pick(3);
    int locals = 0;
    for (int i = 0; i < positives; ++i) out += " " + pattern(pick(preds), bound, false, locals);
    int nots = pick(100) < 40 ? 1 + pick(2) : 0;
    static const char* ops[] = {"==", "!=", "<", ">="};
    for (int i = 0; i < nots; ++i) {
      int loc = 100 + i * 10;
      std::string pat = pattern(pick(preds), bound, true, loc);
      if (locals_used.empty() || chance(40)) {
        out += " not " + pat;
        continue;
      }
      // not { (pattern) tests over its own variables and the outer ones }
      out += " not { " + pat;
      int tests = 1 + pick(2);
      for (int t = 0; t < tests; ++t) {
        std::string a = locals_used[static_cast<std::size_t>(pick(static_cast<int>(locals_used.size())))];
        int op = pick(4);
        std::string b = !bound.empty() && chance(60) ? bound[static_cast<std::size_t>(pick(static_cast<int>(bound.size())))]
                        : op >= 2 ? std::to_string(pick(3))
                                  : value();
        out += fmt::format(" {} {} {}", a, ops[op], b);
      }
      out += " }";
    }
    int tests = bound.empty() ? 0 : pick(3);
    for (int i = 0; i < tests; ++i) {
      std::string a = bound[static_cast<std::size_t>(pick(static_cast<int>(bound.size())))];
      if (chance(20)) a = fmt::format("abs({} - 1)", a);  // a computed test (false on a symbol)
      int op = pick(4);
      // An ordering with a symbol constant is refused by the checker; with a variable bound to
      // a symbol it is false at run time, in both matchers.
      std::string b = chance(50) ? bound[static_cast<std::size_t>(pick(static_cast<int>(bound.size())))]
                      : op >= 2  ? std::to_string(pick(3))
                                 : value();
      out += fmt::format(" {} {} {}", a, ops[op], b);
    }
    return out;
  }

  std::string rule_set() {
    std::string out = "states {";
    for (int p = 0; p < preds; ++p) {
      out += fmt::format(" (P{}", p);
      for (int f = 0; f < arity[static_cast<std::size_t>(p)]; ++f) out += fmt::format(" ?f{}", f);
      out += ")";
    }
    out += " }\npriorities 3;\n";
    int rules = 1 + pick(max_rules);
    std::vector<std::pair<std::string, std::vector<std::string>>> prefixes;  // first pattern, its bindings
    for (int r = 0; r < rules; ++r) {
      std::vector<std::string> bound;
      std::string prefix;
      if (!prefixes.empty() && chance(40)) {
        // Begin as an earlier rule does, so the two share their first nodes.
        auto& [text, vars] = prefixes[static_cast<std::size_t>(pick(static_cast<int>(prefixes.size())))];
        prefix = text;
        bound = vars;
      } else {
        int locals = 0;
        prefix = pattern(pick(preds), bound, false, locals);
        prefixes.emplace_back(prefix, bound);
      }
      out += fmt::format("rule r{} {{ pre {} priority {} }}\n", r, conditions(bound, prefix), 1 + pick(3));
    }
    if (chance(50)) {
      std::vector<std::string> bound;
      out += "goal " + conditions(bound, "") + "\n";
    }
    return out;
  }

  std::vector<Value> fact(SymbolTable& symbols) {
    int p = pick(preds);
    std::vector<Value> f{Value::symbol(symbols.intern(fmt::format("P{}", p)))};
    for (int i = 0; i < arity[static_cast<std::size_t>(p)]; ++i) {
      std::string v = value();
      f.push_back(std::isdigit(static_cast<unsigned char>(v[0])) ? Value::integer(std::stoi(v))
                                                                 : Value::symbol(symbols.intern(v)));
    }
    return f;
  }
};

// An activation's rule and fact ids, level by level or (`as_written`) pattern by pattern in the
// order the rule writes them.
std::string describe(const CompiledRules& rs, const Activation& a, bool as_written = false) {
  const Rule& r = rs.rule(a.rule);
  std::string out = r.name + "(";
  for (std::size_t i = 0; i < a.facts.size(); ++i) {
    FactId f = a.facts[as_written ? r.pattern_level[i] : i];
    out += f.valid() ? fmt::format(" {}", f.value) : std::string(" -");
  }
  return out + " )";
}

}  // namespace

TEST_CASE("RETE and naive matching agree after every delta on 1000 random rule sets") {
  int checked = 0, activations_seen = 0, not_blocks = 0, shared = 0, split = 0;
  for (unsigned seed = 1; seed <= 1000; ++seed) {
    Generator gen = Generator::for_seed(seed);
    std::string text = gen.rule_set();
    not_blocks += text.find("not {") != std::string::npos;
    std::string errors;
    auto compiled = test::compile_text(text, &errors);
    INFO("seed " << seed << "\n" << text << errors);
    REQUIRE(compiled);
    CompiledRules& rs = *compiled;
    for (const BetaNode& n : rs.nodes) shared += n.kind != NodeKind::Terminal && n.children.size() > 1;
    WorkingMemory wm;
    Agenda agenda;
    ReteMatcher rete(rs, wm, agenda);
    split += static_cast<int>(rete.split_groups());
    NaiveMatcher naive(rs);
    for (int step = 0; step < 40; ++step) {
      bool retract = wm.size() > 0 && (gen.chance(35) || wm.size() > 14);
      if (retract) {
        auto live = wm.by_tag();
        FactId f = live[static_cast<std::size_t>(gen.pick(static_cast<int>(live.size())))];
        rete.on_erase(f);
        wm.erase(f);
      } else {
        auto r = wm.insert(gen.fact(rs.symbols));
        if (r.inserted) rete.on_insert(r.id);
      }
      std::vector<Activation> want = naive.activations(wm);
      std::vector<Agenda::Handle> got = agenda.ordered();
      std::string want_text, got_text;
      for (const Activation& a : want) want_text += describe(rs, a) + "\n";
      for (Agenda::Handle h : got) got_text += describe(rs, agenda.get(h)) + "\n";
      INFO("step " << step);
      REQUIRE(got_text == want_text);
      REQUIRE(rete.goal_matches() == naive.goal_matches(wm));
      activations_seen += static_cast<int>(want.size());
      ++checked;
    }
    // Retracting everything leaves no match and no token but the root's.
    for (FactId f : wm.by_tag()) {
      rete.on_erase(f);
      wm.erase(f);
    }
    CHECK(agenda.empty());
    CHECK(rete.token_count() == 1);
    CHECK(rete.goal_matches() == naive.goal_matches(wm));
  }
  CHECK(checked == 40000);
  // The sets are not trivially empty, and they hold what they claim to test.
  CHECK(activations_seen > 10000);
  CHECK(not_blocks > 100);
  CHECK(shared > 200);
  CHECK(split > 50);
}

TEST_CASE("the join order the compiler chooses and the written one: the same agenda after every delta") {
  int reordered = 0, checked = 0;
  for (unsigned seed = 1; seed <= 600; ++seed) {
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
    Agenda agenda_a, agenda_b;
    ReteMatcher a(*opt, wm_a, agenda_a), b(*as_written, wm_b, agenda_b);
    auto insert_both = [&](const std::vector<Value>& f) {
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
  CHECK(checked == 18000);
  CHECK(reordered > 60);  // rules whose network order is not the written one
}
