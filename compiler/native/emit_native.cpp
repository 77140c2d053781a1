#include "native/emit_native.h"

#include <algorithm>
#include <bit>
#include <map>
#include <set>

#include <fmt/format.h>

#include "fas/version.h"
#include "native/native_module.h"

namespace fas {

namespace {

// fact[a][fa] == fact[b][fb], a < b: a join test of level b's condition.
struct Eq {
  std::uint16_t a, fa, b, fb;
};

struct Level {
  bool negated = false;
  AlphaId alpha;
  std::vector<JoinTest> tests;
  std::vector<ExprId> filters;
};

struct Terminal {
  std::string rule;   // the rule's index as the module reports it, or FASC_GOAL_RULE
  std::string label;  // for comments
  std::vector<Level> levels;
  std::vector<Eq> eqs;
  bool keyed = false;  // it has a `not`: its matches are found by their facts when one is blocked
};

// An index of an alpha memory on some of its fields, in field order.
struct IndexSpec {
  AlphaId alpha;
  std::vector<std::uint16_t> fields;
  auto operator<=>(const IndexSpec&) const = default;
};

std::string value_code(const Value& v) {
  std::uint64_t bits = v.kind() == ValueKind::Decimal ? std::bit_cast<std::uint64_t>(v.as_decimal())
                                                      : static_cast<std::uint64_t>(v.as_int());
  return fmt::format("V{{static_cast<std::int64_t>(0x{:x}ull), {}}}", bits, static_cast<int>(v.kind()));
}

const char* op_name(ExprOp op) {
  switch (op) {
#define FASC_EXPR_OP(e, text) \
  case ExprOp::e: return #e;
#include "detail/expr_ops.def"
#undef FASC_EXPR_OP
  }
  return "";
}

class Generator {
 public:
  Generator(const CompiledRules& rs, std::string_view fasb, const std::string& name) : rs_(rs), fasb_(fasb), name_(name) {}

  std::string run() {
    for (std::size_t r = 0; r < rs_.rules.size(); ++r)
      terminals_.push_back(terminal(rs_.rules[r].terminal, fmt::format("{}u", r), fmt::format("rule {}", rs_.rules[r].name)));
    if (rs_.goal) terminals_.push_back(terminal(*rs_.goal, "FASC_GOAL_RULE", "the goal"));
    pos_.resize(rs_.alphas.size());
    neg_.resize(rs_.alphas.size());
    std::string seeds;
    for (std::size_t t = 0; t < terminals_.size(); ++t) {
      const Terminal& term = terminals_[t];
      for (std::size_t l = 0; l < term.levels.size(); ++l) {
        const Level& lv = term.levels[l];
        if (lv.negated) {
          negation_functions(t, static_cast<std::uint16_t>(l));
          seeds += seed_function(t, static_cast<std::uint16_t>(l));
          neg_[lv.alpha.index()].push_back(fmt::format("neg_{}_{}", t, l));
        } else {
          seeds += seed_function(t, static_cast<std::uint16_t>(l));
          pos_[lv.alpha.index()].push_back(fmt::format("pos_{}_{}", t, l));
        }
      }
      if (std::none_of(term.levels.begin(), term.levels.end(), [](const Level& lv) { return !lv.negated; }))
        seeds += seed_function(t, kNoSeed), inits_.push_back(fmt::format("init_{}", t));
    }
    std::string out = header();
    // A namespace of its own around the anonymous one: several generated sources can be compiled
    // as one (a unity build of many rule sets).
    out += fmt::format("namespace fasc_rules_{} {{\nnamespace {{\n\nusing fasc_native::V;", name_);
    out += "\nusing fasc_native::Op;\nusing fasc_native::R;\nusing fasc_native::key;\n\n";
    out += alpha_tests();
    out += filters();
    out += negations_;
    out += seeds;
    out += alpha_code();
    out += entry();
    return out;
  }

 private:
  static constexpr std::uint16_t kNoSeed = 0xFFFF;

  Terminal terminal(NodeId term, std::string rule, std::string label) {
    Terminal t;
    t.rule = std::move(rule);
    t.label = std::move(label);
    std::vector<NodeId> chain;
    for (NodeId n = rs_.node(term).parent; n.valid() && rs_.node(n).kind != NodeKind::Root; n = rs_.node(n).parent) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    for (NodeId id : chain) {
      const BetaNode& n = rs_.node(id);
      Level lv;
      lv.negated = n.kind == NodeKind::Negative;
      lv.alpha = n.alpha;
      lv.tests = n.tests;
      lv.filters = n.filters;
      auto b = static_cast<std::uint16_t>(t.levels.size());
      for (const JoinTest& jt : n.tests) t.eqs.push_back({jt.left.level, jt.left.field, b, jt.right_field});
      t.keyed = t.keyed || lv.negated;
      t.levels.push_back(std::move(lv));
    }
    return t;
  }

  void slots(ExprId id, std::set<std::uint16_t>& out) const {
    const Expr& e = rs_.expr(id);
    if (e.op == ExprOp::Slot) out.insert(e.slot.level);
    if (e.op == ExprOp::Const || e.op == ExprOp::Slot) return;
    slots(e.lhs, out);
    if (operand_count(e.op) == 2) slots(e.rhs, out);
  }

  std::uint32_t index_of(AlphaId alpha, std::vector<std::uint16_t> fields) {
    IndexSpec spec{alpha, std::move(fields)};
    auto [it, added] = index_ids_.emplace(spec, static_cast<std::uint32_t>(indexes_.size()));
    if (added) indexes_.push_back(spec);
    return it->second;
  }

  // A probe of index `idx` from (level, field) pairs, in the index's field order: the key.
  static std::string key_code(const std::vector<std::pair<std::uint16_t, std::string>>& by_field) {
    std::string k = "0";
    for (const auto& [field, value] : by_field) k = fmt::format("key({}, {})", k, value);
    return k;
  }

  std::string expr_code(ExprId id) const {
    const Expr& e = rs_.expr(id);
    switch (e.op) {
      case ExprOp::Const: return fmt::format("R{{{}}}", value_code(e.value));
      case ExprOp::Slot: return fmt::format("R{{r[{}][{}]}}", e.slot.level, e.slot.field);
      case ExprOp::Neg: return fmt::format("fasc_native::negate({})", expr_code(e.lhs));
      default: break;
    }
    std::string a = expr_code(e.lhs);
    std::string b = operand_count(e.op) == 2 ? expr_code(e.rhs) : a;
    const char* fn = is_comparison(e.op) ? "cmp" : is_function(e.op) ? "function" : "arith";
    return fmt::format("fasc_native::{}(Op::{}, {}, {})", fn, op_name(e.op), a, b);
  }

  std::string filter_call(ExprId id) {
    filters_used_.insert(id.value);
    return fmt::format("filter_{}(r)", id.value);
  }

  // The candidates of level `l` of terminal `t` given the levels in `bound`: an index probe on
  // every field an equality ties to a bound level, else the whole alpha memory. Opens a loop
  // over `var`; `indent` is the loop's.
  std::string candidates(const Terminal& t, std::uint16_t l, const std::set<std::uint16_t>& bound, const std::string& var,
                         const std::string& indent, const char* matcher) {
    std::map<std::uint16_t, std::string> by_field;
    for (const Eq& e : t.eqs) {
      if (e.b == l && bound.count(e.a)) by_field.emplace(e.fb, fmt::format("r[{}][{}]", e.a, e.fa));
      else if (e.a == l && bound.count(e.b)) by_field.emplace(e.fa, fmt::format("r[{}][{}]", e.b, e.fb));
    }
    AlphaId alpha = t.levels[l].alpha;
    if (by_field.empty())
      return fmt::format("{}for (std::uint32_t {} : {}.items({}u)) {{\n", indent, var, matcher, alpha.value);
    std::vector<std::uint16_t> fields;
    std::vector<std::pair<std::uint16_t, std::string>> probe;
    for (auto& [f, v] : by_field) fields.push_back(f), probe.emplace_back(f, v);
    std::uint32_t idx = index_of(alpha, fields);
    return fmt::format("{0}if (const fas::JoinBucket* b_{1} = {2}.find({3}, {4}))\n{0}  for (std::uint32_t {1} : *b_{1}) {{\n",
                       indent, var, matcher, idx, key_code(probe));
  }

  // The tests of negated level n against a candidate in r[n]: its equalities and its filters.
  std::string negation_tests(const Terminal& t, std::uint16_t n) {
    std::vector<std::string> parts;
    for (const Eq& e : t.eqs)
      if (e.b == n) parts.push_back(fmt::format("r[{}][{}] == r[{}][{}]", e.a, e.fa, e.b, e.fb));
    for (ExprId f : t.levels[n].filters) parts.push_back(filter_call(f));
    if (parts.empty()) return "true";
    std::string s;
    for (const auto& p : parts) s += (s.empty() ? "" : " && ") + p;
    return s;
  }

  // blocked_T_N: a fact in the memories matches `not` N given the match in r; joins_T_N: the
  // fact g would.
  void negation_functions(std::size_t ti, std::uint16_t n) {
    const Terminal& t = terminals_[ti];
    std::set<std::uint16_t> bound;
    for (std::uint16_t l = 0; l < n; ++l) bound.insert(l);
    std::string tests = negation_tests(t, n);
    negations_ += fmt::format("// {}: `not` at level {}\n", t.label, n);
    negations_ += fmt::format("bool blocked_{}_{}(const fasc_native::Matcher& m, const V** r) {{\n  const V* const was = r[{}];\n  bool hit = false;\n",
                              ti, n, n);
    negations_ += candidates(t, n, bound, "c", "  ", "m");
    negations_ += fmt::format("    r[{0}] = m.row(c);\n    if ({1}) {{\n      hit = true;\n      break;\n    }}\n  }}\n  r[{0}] = was;\n  return hit;\n}}\n",
                              n, tests);
    negations_ += fmt::format("[[maybe_unused]] bool joins_{0}_{1}(const V** r, const V* g) {{\n  const V* const was = r[{1}];\n  r[{1}] = g;\n  bool ok = {2};\n  r[{1}] = was;\n  return ok;\n}}\n\n",
                              ti, n, tests);
  }

  struct Check {
    std::set<std::uint16_t> deps;
    std::string code;
    bool done = false;
  };

  // The checks of terminal t's match, each with the levels it reads, for a search seeded at
  // `seed` (kNoSeed: none, at creation).
  std::vector<Check> checks(std::size_t ti, std::uint16_t seed) {
    const Terminal& t = terminals_[ti];
    bool neg_seed = seed != kNoSeed && t.levels[seed].negated;
    std::vector<Check> out;
    auto ok_level = [&](std::uint16_t l) { return !t.levels[l].negated || (neg_seed && l == seed); };
    for (const Eq& e : t.eqs)
      if (ok_level(e.a) && ok_level(e.b)) out.push_back({{e.a, e.b}, fmt::format("r[{}][{}] == r[{}][{}]", e.a, e.fa, e.b, e.fb)});
    for (std::uint16_t l = 0; l < t.levels.size(); ++l) {
      const Level& lv = t.levels[l];
      if (!lv.negated || (neg_seed && l == seed)) {
        for (ExprId f : lv.filters) {
          Check c;
          slots(f, c.deps);
          c.code = filter_call(f);
          out.push_back(std::move(c));
        }
      }
      if (!lv.negated) continue;
      Check c;
      for (const Eq& e : t.eqs)
        if (e.b == l) c.deps.insert(e.a);
      for (ExprId f : lv.filters) slots(f, c.deps);
      c.deps.erase(l);
      if (neg_seed && l < seed && rs_.alpha(lv.alpha).arity == rs_.alpha(t.levels[seed].alpha).arity) {
        // g joins here too: the match is found (once) at the first `not` g would block.
        Check first = c;
        first.code = fmt::format("!(acc_{0} && joins_{1}_{0}(r, g))", l, ti);
        out.push_back(std::move(first));
      }
      c.code = fmt::format("!blocked_{}_{}(m, r)", ti, l);
      out.push_back(std::move(c));
    }
    return out;
  }

  std::string ready(std::vector<Check>& cs, const std::set<std::uint16_t>& bound, const std::string& indent, const char* fail) {
    std::string s;
    for (Check& c : cs) {
      if (c.done || !std::includes(bound.begin(), bound.end(), c.deps.begin(), c.deps.end())) continue;
      c.done = true;
      s += fmt::format("{}if (!({})) {};\n", indent, c.code, fail);
    }
    return s;
  }

  // pos_T_S (a fact arrived at positive level S: the new matches it makes), neg_T_S (a fact g
  // joins `not` S: the matches, in the memories without g, it blocks now or blocked until now),
  // init_T (a terminal with no positive level: its match at creation).
  std::string seed_function(std::size_t ti, std::uint16_t seed) {
    const Terminal& t = terminals_[ti];
    auto L = static_cast<std::uint16_t>(t.levels.size());
    bool neg_seed = seed != kNoSeed && t.levels[seed].negated;
    std::string s;
    if (seed == kNoSeed) s += fmt::format("// {}: its match at creation\nvoid init_{}(fasc_native::Matcher& m) {{\n", t.label, ti);
    else if (neg_seed)
      s += fmt::format("// {}: a fact g joins the `not` at level {}\nvoid neg_{}_{}(fasc_native::Matcher& m, const V* g, bool gain) {{\n",
                       t.label, seed, ti, seed);
    else s += fmt::format("// {}: a fact arrives at level {}\nvoid pos_{}_{}(fasc_native::Matcher& m, std::uint32_t seed) {{\n", t.label, seed, ti, seed);
    std::uint16_t cap = std::max<std::uint16_t>(L, 1);
    s += fmt::format("  [[maybe_unused]] const V* r[{}] = {{}};\n  std::uint32_t F[{}];\n  for (std::uint32_t& x : F) x = FASC_NO_FACT;\n", cap, cap);
    std::set<std::uint16_t> bound;
    if (seed != kNoSeed) {
      bound.insert(seed);
      if (neg_seed) s += fmt::format("  r[{}] = g;\n", seed);
      else s += fmt::format("  r[{0}] = m.row(seed);\n  F[{0}] = seed;\n", seed);
    }
    if (neg_seed)
      for (std::uint16_t l = 0; l < seed; ++l)
        if (t.levels[l].negated && rs_.alpha(t.levels[l].alpha).arity == rs_.alpha(t.levels[seed].alpha).arity)
          s += fmt::format("  const bool acc_{} = test_{}(g);\n", l, t.levels[l].alpha.value);
    std::vector<Check> cs = checks(ti, seed);
    s += ready(cs, bound, "  ", "return");
    std::string close;
    std::string indent = "  ";
    for (;;) {
      // The next level: the unbound positive one most tied to the bound ones (the first such).
      int best = -1, best_ties = -1;
      for (std::uint16_t l = 0; l < L; ++l) {
        if (t.levels[l].negated || bound.count(l)) continue;
        int ties = 0;
        for (const Eq& e : t.eqs)
          ties += (e.b == l && bound.count(e.a) && (!t.levels[e.a].negated || e.a == seed)) ||
                  (e.a == l && bound.count(e.b) && (!t.levels[e.b].negated || e.b == seed));
        if (ties > best_ties) best = l, best_ties = ties;
      }
      if (best < 0) break;
      auto l = static_cast<std::uint16_t>(best);
      std::string var = fmt::format("c{}", l);
      std::set<std::uint16_t> probe_bound;
      for (std::uint16_t b : bound)
        if (!t.levels[b].negated || b == seed) probe_bound.insert(b);
      std::string loop = candidates(t, l, probe_bound, var, indent, "m");
      bool two = loop.find("\n") != loop.size() - 1;
      s += loop;
      std::string in = indent + (two ? "    " : "  ");
      if (!neg_seed && seed != kNoSeed && l < seed) s += fmt::format("{}if ({} == seed) continue;\n", in, var);
      s += fmt::format("{0}r[{1}] = m.row({2});\n{0}F[{1}] = {2};\n", in, l, var);
      bound.insert(l);
      s += ready(cs, bound, in, "continue");
      close = fmt::format("{}}}\n", indent + (two ? "  " : "")) + close;
      indent = in;
    }
    std::string levels = fmt::format("{}u", L);
    if (neg_seed)
      s += fmt::format("{0}if (gain) m.found({1}, F, {2}, true);\n{0}else m.lose({1}, F, {2});\n", indent, t.rule, levels);
    else s += fmt::format("{}m.found({}, F, {}, {});\n", indent, t.rule, levels, t.keyed ? "true" : "false");
    s += close;
    s += "}\n\n";
    return s;
  }

  std::string alpha_tests() const {
    std::string s;
    for (std::size_t a = 0; a < rs_.alphas.size(); ++a) {
      const AlphaNode& n = rs_.alphas[a];
      std::string cond;
      for (const ConstTest& c : n.consts) {
        std::uint64_t bits = c.value.kind() == ValueKind::Decimal ? std::bit_cast<std::uint64_t>(c.value.as_decimal())
                                                                  : static_cast<std::uint64_t>(c.value.as_int());
        cond += fmt::format("{}x[{}].kind == {} && x[{}].bits == static_cast<std::int64_t>(0x{:x}ull)", cond.empty() ? "" : " && ",
                            c.field, static_cast<int>(c.value.kind()), c.field, bits);
      }
      for (const SameTest& t : n.sames) cond += fmt::format("{}x[{}] == x[{}]", cond.empty() ? "" : " && ", t.a, t.b);
      s += fmt::format("[[maybe_unused]] bool test_{}([[maybe_unused]] const V* x) {{ return {}; }}\n", a, cond.empty() ? "true" : cond);
    }
    return s + "\n";
  }

  std::string filters() const {
    std::string s;
    for (std::uint32_t id : filters_used_)
      s += fmt::format("bool filter_{}(const V* const* r) {{ return fasc_native::truth({}); }}\n", id, expr_code(ExprId(id)));
    return s + "\n";
  }

  // Per alpha: its memory and indexes in (in_A) and out (out_A), and the seeds a fact of it
  // starts; then the discrimination of a fact to the alphas it passes.
  std::string alpha_code() {
    std::string s;
    std::vector<std::vector<std::uint32_t>> alpha_indexes(rs_.alphas.size());
    for (std::size_t i = 0; i < indexes_.size(); ++i) alpha_indexes[indexes_[i].alpha.index()].push_back(static_cast<std::uint32_t>(i));
    for (std::size_t a = 0; a < rs_.alphas.size(); ++a) {
      auto idx_key = [&](std::uint32_t i) {
        std::vector<std::pair<std::uint16_t, std::string>> by;
        for (std::uint16_t f : indexes_[i].fields) by.emplace_back(f, fmt::format("x[{}]", f));
        return key_code(by);
      };
      s += fmt::format("void in_{}(fasc_native::Matcher& m, std::uint32_t f, [[maybe_unused]] const V* x) {{\n  m.alpha_add({}u, f);\n", a, a);
      for (std::uint32_t i : alpha_indexes[a]) s += fmt::format("  m.index_add({}, {}, f);\n", i, idx_key(i));
      s += fmt::format("}}\nvoid out_{}([[maybe_unused]] fasc_native::Matcher& m, [[maybe_unused]] std::uint32_t f, [[maybe_unused]] const V* x) {{\n", a);
      for (std::uint32_t i : alpha_indexes[a]) s += fmt::format("  m.index_erase({}, {}, f);\n", i, idx_key(i));
      s += fmt::format("}}\nvoid pos_{}([[maybe_unused]] fasc_native::Matcher& m, [[maybe_unused]] std::uint32_t f) {{\n", a);
      for (const auto& call : pos_[a]) s += fmt::format("  {}(m, f);\n", call);
      s += fmt::format("}}\nvoid neg_{}([[maybe_unused]] fasc_native::Matcher& m, [[maybe_unused]] const V* g, [[maybe_unused]] bool gain) {{\n", a);
      for (const auto& call : neg_[a]) s += fmt::format("  {}(m, g, gain);\n", call);
      s += "}\n";
    }
    s += "\nstruct AlphaCode {\n  bool (*test)(const V*);\n  void (*in)(fasc_native::Matcher&, std::uint32_t, const V*);\n"
         "  void (*out)(fasc_native::Matcher&, std::uint32_t, const V*);\n  void (*pos)(fasc_native::Matcher&, std::uint32_t);\n"
         "  void (*neg)(fasc_native::Matcher&, const V*, bool);\n  bool has_neg;\n};\n";
    s += fmt::format("const std::array<AlphaCode, {}> kAlphas = {{{{\n", rs_.alphas.size());
    for (std::size_t a = 0; a < rs_.alphas.size(); ++a)
      s += fmt::format("    {{test_{0}, in_{0}, out_{0}, pos_{0}, neg_{0}, {1}}},\n", a, neg_[a].empty() ? "false" : "true");
    s += "}};\n\n";
    // Discrimination: by arity, then by field 0's constant (a sorted table), then the rest.
    std::map<std::uint16_t, std::vector<std::pair<std::pair<int, std::uint64_t>, std::uint32_t>>> by_head;
    std::map<std::uint16_t, std::vector<std::uint32_t>> rest;
    std::size_t max_arity = 1, max_accept = 1;
    std::map<std::uint16_t, std::size_t> per_arity;
    for (std::size_t a = 0; a < rs_.alphas.size(); ++a) {
      const AlphaNode& n = rs_.alphas[a];
      max_arity = std::max<std::size_t>(max_arity, n.arity);
      max_accept = std::max(max_accept, ++per_arity[n.arity]);
      auto head = std::find_if(n.consts.begin(), n.consts.end(), [](const ConstTest& c) { return c.field == 0; });
      if (head == n.consts.end()) {
        rest[n.arity].push_back(static_cast<std::uint32_t>(a));
        continue;
      }
      std::uint64_t bits = head->value.kind() == ValueKind::Decimal ? std::bit_cast<std::uint64_t>(head->value.as_decimal())
                                                                    : static_cast<std::uint64_t>(head->value.as_int());
      by_head[n.arity].push_back({{static_cast<int>(head->value.kind()), bits}, static_cast<std::uint32_t>(a)});
    }
    stride_ = max_arity;
    s += "struct Disc {\n  std::uint8_t kind;\n  std::uint64_t bits;\n  std::uint32_t alpha;\n};\n"
         "bool disc_less(const Disc& a, const Disc& b) { return a.kind != b.kind ? a.kind < b.kind : a.bits < b.bits; }\n";
    std::set<std::uint16_t> arities;
    for (auto& [ar, v] : by_head) {
      std::sort(v.begin(), v.end());
      arities.insert(ar);
      s += fmt::format("const std::array<Disc, {}> kDisc{} = {{{{\n", v.size(), ar);
      for (const auto& [k, a] : v) s += fmt::format("    {{{}, 0x{:x}ull, {}u}},\n", k.first, k.second, a);
      s += "}};\n";
    }
    for (auto& [ar, v] : rest) {
      arities.insert(ar);
      s += fmt::format("const std::array<std::uint32_t, {}> kRest{} = {{", v.size(), ar);
      for (std::uint32_t a : v) s += fmt::format("{}u, ", a);
      s += "};\n";
    }
    max_accept_ = max_accept;
    s += "// The alphas a fact passes, into out; how many.\nstd::uint32_t accept([[maybe_unused]] const V* x, std::uint32_t arity, [[maybe_unused]] std::uint32_t* out) {\n"
         "  std::uint32_t n = 0;\n  switch (arity) {\n";
    for (std::uint16_t ar : arities) {
      s += fmt::format("    case {}: {{\n", ar);
      if (by_head.count(ar))
        s += fmt::format("      auto range = std::equal_range(kDisc{0}.begin(), kDisc{0}.end(), Disc{{x[0].kind, static_cast<std::uint64_t>(x[0].bits), 0}}, disc_less);\n"
                         "      for (auto d = range.first; d != range.second; ++d)\n        if (kAlphas[d->alpha].test(x)) out[n++] = d->alpha;\n", ar);
      if (rest.count(ar))
        s += fmt::format("      for (std::uint32_t a : kRest{})\n        if (kAlphas[a].test(x)) out[n++] = a;\n", ar);
      s += "      break;\n    }\n";
    }
    s += "    default: break;\n  }\n  return n;\n}\n\n";
    return s;
  }

  std::string header() const {
    return fmt::format(
        "// Generated by fasc {} (fasc compile --native): the matcher of rule set `{}`, specialised to\n"
        "// its network. Do not edit; generate it again from the rule files.\n"
        "#include <algorithm>\n#include <array>\n#include <cstdint>\n\n#include \"fasc_native_support.h\"\n\n",
        kVersion, name_);
  }

  std::string entry() {
    std::string s;
    std::size_t levels = 1;
    for (const Terminal& t : terminals_) levels = std::max(levels, t.levels.size());
    s += fmt::format("constexpr std::uint32_t kStride = {}, kMaxAccept = {};\n\n", stride_, max_accept_);
    s += "void* create(const fasc_native_host* host) {\n";
    s += fmt::format("  auto* m = new fasc_native::Matcher(*host, kStride, {}u, {}u, {}u);\n", levels, rs_.alphas.size(), indexes_.size());
    for (const auto& i : inits_) s += fmt::format("  {}(*m);\n", i);
    s += "  return m;\n}\n";
    s += "void destroy(void* p) { delete static_cast<fasc_native::Matcher*>(p); }\n";
    s += "void insert(void* p, std::uint32_t f, const fasc_value* fields, std::uint32_t arity) {\n"
         "  if (arity > kStride) return;  // no condition has so many fields\n"
         "  auto& m = *static_cast<fasc_native::Matcher*>(p);\n"
         "  std::array<std::uint32_t, kMaxAccept> acc;\n"
         "  const V* x = m.store(f, fields, arity);\n"
         "  std::uint32_t n = accept(x, arity, acc.data());\n"
         "  // The matches f blocks go first, found in the memories without it; then f goes in, and\n"
         "  // the matches it makes come.\n"
         "  for (std::uint32_t i = 0; i < n; ++i)\n    if (kAlphas[acc[i]].has_neg) kAlphas[acc[i]].neg(m, x, false);\n"
         "  for (std::uint32_t i = 0; i < n; ++i) kAlphas[acc[i]].in(m, f, x);\n"
         "  for (std::uint32_t i = 0; i < n; ++i) kAlphas[acc[i]].pos(m, f);\n}\n";
    s += "void erase(void* p, std::uint32_t f) {\n"
         "  auto& m = *static_cast<fasc_native::Matcher*>(p);\n"
         "  if (!m.present(f)) return;\n"
         "  const V* x = m.row(f);\n"
         "  std::array<std::uint32_t, kMaxAccept> acc;\n"
         "  std::uint32_t n = m.alphas_of(f, acc.data());\n"
         "  // f's matches go, then f; then the matches it blocked come, found in the memories without it.\n"
         "  m.drop_matches_of(f);\n"
         "  for (std::uint32_t i = 0; i < n; ++i) kAlphas[acc[i]].out(m, f, x);\n"
         "  m.alpha_remove_all(f);\n"
         "  for (std::uint32_t i = 0; i < n; ++i)\n    if (kAlphas[acc[i]].has_neg) kAlphas[acc[i]].neg(m, x, true);\n"
         "  m.forget(f);\n}\n";
    s += "std::uint64_t goal_matches(const void* p) { return static_cast<const fasc_native::Matcher*>(p)->goal_matches(); }\n\n";
    // The rule set's bytes, as octal escapes in string pieces (quicker to compile than a list).
    s += "const char kFasb[] =\n";
    for (std::size_t i = 0; i < fasb_.size(); i += 48) {
      s += "    \"";
      for (std::size_t j = i; j < std::min(fasb_.size(), i + 48); ++j) s += fmt::format("\\{:o}", static_cast<unsigned char>(fasb_[j]));
      s += "\"\n";
    }
    if (fasb_.empty()) s += "    \"\"\n";
    s += ";\n\n";
    s += fmt::format(
        "const fasc_native_module kModule = {{\n    FASC_NATIVE_ABI, \"{}\", 0x{:x}ull, 0x{:x}ull,\n"
        "    reinterpret_cast<const unsigned char*>(kFasb), sizeof kFasb - 1, \"{}\",\n"
        "    create, destroy, insert, erase, goal_matches}};\n\n}}  // namespace\n}}  // namespace fasc_rules_{}\n\n",
        kVersion, native_support_hash(), native_network_hash(rs_), name_, name_);
    s += fmt::format(
        "// A host that compiles these sources in calls {0}_native(); a module file is found by\n"
        "// fasc_native_module_v1 (left out with FASC_NATIVE_LINKED, so that several rule sets link).\n"
        "extern \"C\" __attribute__((visibility(\"default\"))) const fasc_native_module* {0}_native(void) {{ return &fasc_rules_{0}::kModule; }}\n"
        "#ifndef FASC_NATIVE_LINKED\n"
        "extern \"C\" __attribute__((visibility(\"default\"))) const fasc_native_module* fasc_native_module_v1(void) {{ return &fasc_rules_{0}::kModule; }}\n"
        "#endif\n",
        name_);
    return s;
  }

  const CompiledRules& rs_;
  std::string_view fasb_;
  std::string name_;
  std::vector<Terminal> terminals_;
  std::map<IndexSpec, std::uint32_t> index_ids_;
  std::vector<IndexSpec> indexes_;
  std::set<std::uint32_t> filters_used_;
  std::vector<std::vector<std::string>> pos_, neg_;
  std::vector<std::string> inits_;
  std::string negations_;
  std::size_t stride_ = 1, max_accept_ = 1;
};

}  // namespace

NativeSources emit_native(const CompiledRules& rs, std::string_view fasb, const std::string& name) {
  NativeSources out;
  out.main = name + ".cpp";
  out.files.push_back({out.main, Generator(rs, fasb, name).run()});
  for (const NativeSupportFile& f : native_support_files()) out.files.push_back({std::string(f.name), std::string(f.text)});
  return out;
}

}  // namespace fas
