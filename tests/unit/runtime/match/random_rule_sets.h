// Seeded random rule sets (states, rules with joins, `not`s, `not { }` blocks with tests, computed
// tests, shared prefixes; a goal half the time) and random facts for them: the matchers'
// differential tests (RETE against naive, the two join orders, native against RETE).
#pragma once

#include <cctype>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "detail/working_memory.h"

namespace fas::test {

struct Generator {
  std::mt19937 rng;
  int preds = 3;
  int max_rules = 5;
  int const_percent = 30;  // of pattern fields
  bool rhs = false;        // rules with right-hand sides (adds, actions, delays computed from the match)
  // `not`s with one ordering test and no equality (`not { (P1 ?_ ?o) ?o > ?v0 }`), which the
  // native back end answers by ordered extremes; facts then hold decimals too.
  bool ordered_nots = false;
  // Rules that delete some of the facts they match (`?d0 <- (P1 ...)` ... `delete ?d0`), with rhs.
  bool deletes = false;
  std::vector<int> arity;
  std::vector<std::string> values{"a", "b", "0", "1", "2", "1.5"};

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

  // Conditions after `prefix_text` (a rule's first pattern; nothing for the goal). With `deletes`
  // and `fact_vars` (a rule's, not the goal's), some positive ones are named (`?d0 <- (...)`)
  // into fact_vars, for the rule to delete.
  std::string conditions(std::vector<std::string>& bound, std::string prefix_text, std::vector<std::string>* fact_vars = nullptr) {
    std::string out = prefix_text;
    int positives = 1 + pick(3);
    int locals = 0;
    for (int i = 0; i < positives; ++i) {
      out += " ";
      if (deletes && fact_vars && chance(50)) {
        fact_vars->push_back(fmt::format("?d{}", fact_vars->size()));
        out += fact_vars->back() + " <- ";
      }
      out += pattern(pick(preds), bound, false, locals);
    }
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
    if (ordered_nots && !bound.empty() && chance(45)) out += " " + ordered_not(bound);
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

  // not { (Pq ...) ?o OP x }: ?o at one field, the others wildcards or constants; x a bound
  // variable, an integer or a decimal; the test written either way round.
  std::string ordered_not(const std::vector<std::string>& bound) {
    int q = pick(preds);
    int at = pick(arity[static_cast<std::size_t>(q)]);
    std::string pat = fmt::format("(P{}", q);
    for (int f = 0; f < arity[static_cast<std::size_t>(q)]; ++f)
      pat += f == at ? " ?o" : chance(25) ? " " + value() : " ?_";
    pat += ")";
    static const char* ops[] = {"<", "<=", ">", ">="};
    const char* op = ops[pick(4)];
    int k = pick(4);
    std::string x = k < 2 ? bound[static_cast<std::size_t>(pick(static_cast<int>(bound.size())))] : k == 2 ? std::to_string(pick(3)) : "1.5";
    std::string test = chance(50) ? fmt::format("?o {} {}", op, x) : fmt::format("{} {} ?o", x, op);
    return fmt::format("not {{ {} {} }}", pat, test);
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
      if (!rhs) {
        out += fmt::format("rule r{} {{ pre {} priority {} }}\n", r, conditions(bound, prefix), 1 + pick(3));
        continue;
      }
      std::vector<std::string> fact_vars;
      std::string pre = conditions(bound, prefix, &fact_vars);
      std::string right = right_side(bound);
      std::string deleted;
      for (const std::string& d : fact_vars)
        if (chance(70)) deleted += " " + d;
      if (!deleted.empty()) right = " delete" + deleted + right;
      out += fmt::format("rule r{} {{ pre {}{} priority {} }}\n", r, pre, right, 1 + pick(3));
    }
    if (chance(50)) {
      std::vector<std::string> bound;
      out += "goal " + conditions(bound, "") + "\n";
    }
    return out;
  }

  // A computed field: a bound variable, a constant, or arithmetic on them that can fail (a symbol
  // in a sum, a division by zero).
  std::string term(const std::vector<std::string>& bound) {
    auto var = [&] { return bound[static_cast<std::size_t>(pick(static_cast<int>(bound.size())))]; };
    switch (pick(5)) {
      case 0: return var();
      case 1: return value();
      case 2: return fmt::format("({} + {})", var(), var());
      case 3: return fmt::format("({} * 2)", var());
      default: return fmt::format("({} / ({} - 1))", var(), var());
    }
  }
  // A rule's adds, action and delay over the variables its conditions bind.
  std::string right_side(const std::vector<std::string>& bound) {
    if (bound.empty()) return "";
    std::string out;
    int q = pick(preds);
    out += fmt::format(" add (P{}", q);
    for (int f = 0; f < arity[static_cast<std::size_t>(q)]; ++f) out += " " + term(bound);
    out += ")";
    if (chance(50)) out += fmt::format(" action (emit {} {})", term(bound), term(bound));
    if (chance(40)) {
      // A constant delay must be a number (the checker says so); a computed one is checked when
      // it fires.
      std::string d = term(bound);
      out += " delay " + (std::isalpha(static_cast<unsigned char>(d[0])) ? "1" : d);
    }
    return out;
  }

  std::vector<Value> fact(SymbolTable& symbols) {
    int p = pick(preds);
    std::vector<Value> f{Value::symbol(symbols.intern(fmt::format("P{}", p)))};
    for (int i = 0; i < arity[static_cast<std::size_t>(p)]; ++i) {
      std::string v = value();
      if (v.find('.') != std::string::npos) f.push_back(Value::decimal(std::stod(v)));
      else f.push_back(std::isdigit(static_cast<unsigned char>(v[0])) ? Value::integer(std::stoi(v))
                                                                      : Value::symbol(symbols.intern(v)));
    }
    return f;
  }

  // One random change to `wm`, as the differential tests make them: a live fact retracted (35% of
  // the time, or always past 14 facts), else a random fact asserted. `erasing(f)` runs while f is
  // still there, `inserted(f)` once a fact new to `wm` is in.
  template <class Inserted, class Erasing>
  void delta(WorkingMemory& wm, SymbolTable& symbols, Inserted&& inserted, Erasing&& erasing) {
    if (wm.size() > 0 && (chance(35) || wm.size() > 14)) {
      auto live = wm.by_tag();
      FactId f = live[static_cast<std::size_t>(pick(static_cast<int>(live.size())))];
      erasing(f);
      wm.erase(f);
      return;
    }
    auto r = wm.insert(fact(symbols));
    if (r.inserted) inserted(r.id);
  }
};

// An activation's rule and fact ids, level by level or (`as_written`) pattern by pattern in the
// order the rule writes them.
inline std::string describe(const CompiledRules& rs, const Activation& a, bool as_written = false) {
  const Rule& r = rs.rule(a.rule);
  std::string out = r.name + "(";
  for (std::size_t i = 0; i < a.facts.size(); ++i) {
    FactId f = a.facts[as_written ? r.pattern_level[i] : i];
    out += f.valid() ? fmt::format(" {}", f.value) : std::string(" -");
  }
  return out + " )";
}

}  // namespace fas::test
