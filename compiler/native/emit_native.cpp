#include "native/emit_native.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "detail/hash.h"  // value_bits: a value's 64 bits, as fasc_value holds them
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
  std::optional<std::uint32_t> rule;  // the rule's index as the module reports it; none: the goal
  std::string label;  // for comments
  std::vector<Level> levels;
  std::vector<Eq> eqs;
  // Its memo (docs/architecture.md, "Two back ends, one seam"): the positive levels whose matches
  // are kept, joined in one probe by the levels outside it. memo < 0: none.
  int memo = -1;
  std::vector<bool> in_memo;  // per level
};

// An index on some fields, in order: of an alpha memory's facts (memo < 0, every level 0), or
// of a memo's tuples ((level, field) pairs).
struct IndexSpec {
  AlphaId alpha;
  int memo = -1;
  std::vector<std::pair<std::uint16_t, std::uint16_t>> fields;
  auto operator<=>(const IndexSpec&) const = default;
};

std::string value_code(const Value& v) {
  return fmt::format("V{{static_cast<std::int64_t>(0x{:x}ull), {}}}", value_bits(v), static_cast<int>(v.kind()));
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
      terminals_.push_back(terminal(rs_.rules[r].terminal, static_cast<std::uint32_t>(r), fmt::format("rule {}", rs_.rules[r].name)));
    if (rs_.goal) terminals_.push_back(terminal(*rs_.goal, std::nullopt, "the goal"));
    choose_memos();
    pos_.resize(rs_.alphas.size());
    neg_.resize(rs_.alphas.size());
    for (std::size_t t = 0; t < terminals_.size(); ++t) {
      const Terminal& term = terminals_[t];
      for (std::size_t l = 0; l < term.levels.size(); ++l) {
        const Level& lv = term.levels[l];
        (lv.negated ? neg_ : pos_)[lv.alpha.index()].push_back(seed_function(t, static_cast<std::uint16_t>(l)));
      }
      // Its whole join (for a recomputing matcher; a terminal of `not`s alone: its match at creation).
      in_full_ = true;
      full_.push_back({seed_function(t, kNoSeed), guards(term)});
      in_full_ = false;
      if (std::none_of(term.levels.begin(), term.levels.end(), [](const Level& lv) { return !lv.negated; }))
        inits_.push_back(full_.back().call);
    }
    std::string out = header();
    // A namespace of its own around the anonymous one: several generated sources can be compiled
    // as one (a unity build of many rule sets).
    out += fmt::format("namespace fasc_rules_{} {{\nnamespace {{\n\nusing fasc_native::V;", name_);
    out += "\nusing fasc_native::Op;\nusing fasc_native::R;\nusing fasc_native::key;\n\n";
    out += alpha_tests();
    out += filters();
    out += "void memo_add(fasc_native::Matcher&, std::uint32_t, const std::uint32_t*, std::uint32_t, const V* const*);\n\n";
    for (const std::string& shape : shape_texts_) out += shape;
    out += params_;
    out += alpha_code();
    out += firings();
    out += entry();
    return out;
  }

 private:
  static constexpr std::uint16_t kNoSeed = 0xFFFF;

  Terminal terminal(NodeId term, std::optional<std::uint32_t> rule, std::string label) {
    Terminal t;
    t.rule = rule;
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

  // A predicate: the constant at field 0, with the arity.
  using Head = std::tuple<std::uint16_t, int, std::uint64_t>;
  static Head head_of(std::uint16_t arity, const Value& v) { return Head{arity, static_cast<int>(v.kind()), value_bits(v)}; }
  // A level's predicate (none: its pattern has a variable at field 0).
  std::optional<Head> head(AlphaId alpha) const {
    const AlphaNode& n = rs_.alpha(alpha);
    for (const ConstTest& c : n.consts)
      if (c.field == 0) return head_of(n.arity, c.value);
    return std::nullopt;
  }

  // Each terminal's memo: the largest set (two levels at least) of its positive levels joined by
  // equalities among them, of those before the run of often-changed ones it ends with, if a
  // positive level is left outside it. A predicate is often changed when at least half the rules
  // add or delete it (in a search each firing and its undo change those). The interpreter asks
  // a rule's author for the same order (what changes most goes last), and keeps the partial
  // matches before it in its beta memories; the memo keeps those before the run.
  void choose_memos() {
    for (std::size_t k = 0; k < rs_.rules.size(); ++k) {
      const Rule& rule = rs_.rules[k];
      std::set<Head> heads;
      for (std::uint16_t l : rule.deletes)
        if (auto h = head(terminals_[k].levels[l].alpha)) heads.insert(*h);
      for (const Template& t : rule.adds)
        if (!t.fields.empty() && rs_.expr(t.fields[0]).op == ExprOp::Const)
          heads.insert(head_of(static_cast<std::uint16_t>(t.fields.size()), rs_.expr(t.fields[0]).value));
      for (const Head& h : heads) ++changed_by_[h];
    }
    for (Terminal& t : terminals_) {
      auto L = static_cast<std::uint16_t>(t.levels.size());
      t.in_memo.assign(L, false);
      auto often = [&](std::uint16_t l) {
        std::optional<Head> h = head(t.levels[l].alpha);
        if (!h) return true;
        auto it = changed_by_.find(*h);
        return it != changed_by_.end() && 2 * it->second >= rs_.rules.size();
      };
      // The positive levels before the trailing run of often-changed ones.
      std::uint16_t end = L;
      while (end > 0 && (t.levels[end - 1].negated || often(static_cast<std::uint16_t>(end - 1)))) --end;
      std::vector<std::uint16_t> stable;
      for (std::uint16_t l = 0; l < end; ++l)
        if (!t.levels[l].negated) stable.push_back(l);
      // Their components by equalities among them (a memo with a cross product could hold far more
      // than the matches it serves).
      std::vector<std::uint16_t> comp(L);
      for (std::uint16_t l = 0; l < L; ++l) comp[l] = l;
      auto find = [&](std::uint16_t x) {
        while (comp[x] != x) x = comp[x] = comp[comp[x]];
        return x;
      };
      std::vector<char> is_stable(L, 0);
      for (std::uint16_t l : stable) is_stable[l] = 1;
      for (const Eq& e : t.eqs)
        if (is_stable[e.a] && is_stable[e.b]) comp[find(e.a)] = find(e.b);
      std::map<std::uint16_t, std::vector<std::uint16_t>> groups;
      for (std::uint16_t l : stable) groups[find(l)].push_back(l);
      const std::vector<std::uint16_t>* best = nullptr;
      for (const auto& [root, members] : groups)
        if (!best || members.size() > best->size()) best = &members;
      std::size_t positives = 0;
      for (const Level& lv : t.levels) positives += !lv.negated;
      if (!best || best->size() < 2 || best->size() == positives) continue;
      for (std::uint16_t l : *best) t.in_memo[l] = true;
      t.memo = static_cast<int>(memo_terminal_.size());
      memo_terminal_.push_back(static_cast<std::uint32_t>(&t - terminals_.data()));
    }
  }

  std::uint32_t index_of(AlphaId alpha, const std::vector<std::uint16_t>& fields) {
    IndexSpec spec{alpha, -1, {}};
    for (std::uint16_t f : fields) spec.fields.emplace_back(0, f);
    return index_of(std::move(spec));
  }
  std::uint32_t index_of(IndexSpec spec) {
    auto [it, added] = index_ids_.emplace(spec, static_cast<std::uint32_t>(indexes_.size()));
    if (added) indexes_.push_back(spec), index_in_full_.push_back(false);
    if (in_full_) index_in_full_[it->second] = true;
    return it->second;
  }

  // A probe's key from its (field, value) pairs, in the index's order.
  static std::string key_code(const std::vector<std::pair<std::uint16_t, std::string>>& by_field) {
    std::string k = "0";
    for (const auto& [field, value] : by_field) k = fmt::format("key({}, {})", k, value);
    return k;
  }

  // `consts`: the constants are read from a table `c` (their values appended to it), not written
  // in, so that expressions differing only in constants read alike.
  std::string expr_code(ExprId id, std::vector<std::string>* consts = nullptr) const {
    const Expr& e = rs_.expr(id);
    switch (e.op) {
      case ExprOp::Const:
        if (!consts) return fmt::format("R{{{}}}", value_code(e.value));
        consts->push_back(value_code(e.value));
        return fmt::format("R{{c[{}]}}", consts->size() - 1);
      case ExprOp::Slot: return fmt::format("R{{r[{}][{}]}}", e.slot.level, e.slot.field);
      case ExprOp::Neg: return fmt::format("fasc_native::negate({})", expr_code(e.lhs, consts));
      default: break;
    }
    std::string a = expr_code(e.lhs, consts);
    std::string b = operand_count(e.op) == 2 ? expr_code(e.rhs, consts) : a;
    const char* fn = is_comparison(e.op) ? "cmp" : is_function(e.op) ? "function" : "arith";
    return fmt::format("fasc_native::{}(Op::{}, {}, {})", fn, op_name(e.op), a, b);
  }

  // A slot or a constant: a value that is there, with no error to carry (else nothing).
  std::optional<std::string> atom_code(ExprId id) const {
    const Expr& e = rs_.expr(id);
    if (e.op == ExprOp::Const) return value_code(e.value);
    if (e.op == ExprOp::Slot) return fmt::format("r[{}][{}]", e.slot.level, e.slot.field);
    return std::nullopt;
  }

  // What a filter returns: a comparison of two slots or constants (most tests: `?a != ?b`,
  // `?x > 3`) as the value comparison itself, inline; anything else through the Result of
  // its expression, as the interpreter computes it.
  std::string filter_body(ExprId id) const {
    const Expr& e = rs_.expr(id);
    if (is_comparison(e.op)) {
      auto a = atom_code(e.lhs), b = atom_code(e.rhs);
      if (a && b) {
        if (e.op == ExprOp::Eq) return fmt::format("{} == {}", *a, *b);
        if (e.op == ExprOp::Ne) return fmt::format("!({} == {})", *a, *b);
        return fmt::format("fasc_native::order(Op::{}, {}, {})", op_name(e.op), *a, *b);
      }
    }
    return fmt::format("fasc_native::truth({})", expr_code(id));
  }

  // A filter's function, one for each distinct expression (rules that test alike share it).
  std::string filter_call(ExprId id) {
    auto [it, added] = filters_.emplace(filter_body(id), static_cast<std::uint32_t>(filters_.size()));
    return fmt::format("filter_{}(r)", it->second);
  }

  // An id the generated code reads from its function's parameter table (p), not as a literal:
  // functions that differ only in such ids (rules of one shape) are one function.
  std::string slot(std::uint32_t value) {
    params_now_.push_back(value);
    return fmt::format("p[{}]", params_now_.size() - 1);
  }

  // The candidates of level `l` of terminal `t` given the levels in `bound`: an index probe on
  // every field an equality ties to a bound level, else the whole alpha memory. Opens a loop
  // over `var`; `indent` is the loop's.
  // The (level, field)s of the levels `in` that an equality ties to a level in `bound`, each with
  // the bound value it is probed by, in (level, field) order.
  template <class In>
  static std::map<std::pair<std::uint16_t, std::uint16_t>, std::string> probe_values(const Terminal& t, In in,
                                                                                     const std::set<std::uint16_t>& bound) {
    std::map<std::pair<std::uint16_t, std::uint16_t>, std::string> by_field;
    for (const Eq& e : t.eqs) {
      if (in(e.b) && bound.count(e.a)) by_field.emplace(std::pair(e.b, e.fb), fmt::format("r[{}][{}]", e.a, e.fa));
      else if (in(e.a) && bound.count(e.b)) by_field.emplace(std::pair(e.a, e.fa), fmt::format("r[{}][{}]", e.b, e.fb));
    }
    return by_field;
  }

  std::string candidates(const Terminal& t, std::uint16_t l, const std::set<std::uint16_t>& bound, const std::string& var,
                         const std::string& indent, const char* matcher) {
    auto by_field = probe_values(t, [&](std::uint16_t x) { return x == l; }, bound);
    AlphaId alpha = t.levels[l].alpha;
    if (by_field.empty())
      return fmt::format("{}for (std::uint32_t {} : {}.items({})) {{\n", indent, var, matcher, slot(alpha.value));
    std::vector<std::uint16_t> fields;
    std::vector<std::pair<std::uint16_t, std::string>> probe;
    for (auto& [at, v] : by_field) fields.push_back(at.second), probe.emplace_back(at.second, v);
    std::uint32_t idx = index_of(alpha, fields);
    return fmt::format("{0}if (const fas::JoinBucket* b_{1} = {2}.find({3}, {4}))\n{0}  for (std::uint32_t {1} : *b_{1}) {{\n",
                       indent, var, matcher, slot(idx), key_code(probe));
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

  // A `not` that asks only whether some fact of its alpha memory has field `field` ordered `op`
  // against a value of the match (no equality, one ordering test, e.g. `not { (junction ?_ ?b ?_
  // ?_ ?_) ?b > ?bp }`): answered by the memory's ordered extremes instead of a scan.
  struct OrderedNot {
    std::uint16_t field;
    ExprOp op;    // field op value
    ExprId value;
  };
  std::optional<OrderedNot> ordered_not(const Terminal& t, std::uint16_t n) const {
    const Level& lv = t.levels[n];
    if (!lv.negated || lv.filters.size() != 1) return std::nullopt;
    for (const Eq& e : t.eqs)
      if (e.a == n || e.b == n) return std::nullopt;
    const Expr& f = rs_.expr(lv.filters[0]);
    ExprOp op = f.op;
    if (op != ExprOp::Lt && op != ExprOp::Le && op != ExprOp::Gt && op != ExprOp::Ge) return std::nullopt;
    auto own = [&](ExprId id) { return rs_.expr(id).op == ExprOp::Slot && rs_.expr(id).slot.level == n; };
    auto reads_n = [&](ExprId id) {
      std::set<std::uint16_t> levels;
      slots(id, levels);
      return levels.count(n) > 0;
    };
    ExprId field = f.lhs, value = f.rhs;
    if (!own(field)) {
      std::swap(field, value);
      op = op == ExprOp::Lt ? ExprOp::Gt : op == ExprOp::Le ? ExprOp::Ge : op == ExprOp::Gt ? ExprOp::Lt : ExprOp::Le;
    }
    if (!own(field) || reads_n(value)) return std::nullopt;
    return OrderedNot{rs_.expr(field).slot.field, op, value};
  }

  std::uint32_t extremes_of(AlphaId alpha, std::uint16_t field) {
    auto [it, added] = extreme_ids_.emplace(std::pair(alpha, field), static_cast<std::uint32_t>(extremes_.size()));
    if (added) extremes_.emplace_back(alpha, field), extremes_in_full_.push_back(false);
    if (in_full_) extremes_in_full_[it->second] = true;
    return it->second;
  }

  // In a whole join (what a recomputing matcher runs), a candidate from an index may be a held
  // fact, dead (Matcher::hold): skipped. (A scan of the alpha memory itself sees its live facts
  // only.) Any fact may be held, not only those of the predicates rules change: a host's
  // retraction under the trail holds its fact too (Environment::retract_fact).
  std::string dead_skip(const std::string& var, const std::string& indent) const {
    if (!in_full_) return {};
    return fmt::format("{}if (!m.live({})) continue;\n", indent, var);
  }

  // Inline: whether a fact in the memories matches `not` n given the match in r (r[n] is
  // borrowed for the candidate and given back); on a hit, `fail`.
  std::string blocked_code(const Terminal& t, std::uint16_t n, const std::string& indent, const char* fail) {
    if (std::optional<OrderedNot> o = ordered_not(t, n)) {
      // The value failing to compute (or not a number) makes the test false for every fact.
      std::uint32_t id = extremes_of(t.levels[n].alpha, o->field);
      return fmt::format("{0}{{  // the `not` at level {1}: an ordered lookup\n{0}  const R x_{1} = {2};\n"
                         "{0}  if (x_{1}.ok() && m.extremes({3}).any(Op::{4}, x_{1}.value)) {5};\n{0}}}\n",
                         indent, n, expr_code(o->value), slot(id), op_name(o->op), fail);
    }
    std::set<std::uint16_t> bound;
    for (std::uint16_t l = 0; l < n; ++l) bound.insert(l);
    std::string tests = negation_tests(t, n);
    std::string in = indent + "  ";
    std::string loop = candidates(t, n, bound, "c", in, "m");
    bool two = loop.find("\n") != loop.size() - 1;
    std::string body = in + (two ? "    " : "  ");
    return fmt::format("{0}{{  // the `not` at level {2}\n{1}const V* const was = r[{2}];\n{1}bool hit = false;\n{3}{8}"
                       "{4}r[{2}] = m.row(c);\n{4}if ({5}) {{\n{4}  hit = true;\n{4}  break;\n{4}}}\n{6}}}\n"
                       "{1}r[{2}] = was;\n{1}if (hit) {7};\n{0}}}\n",
                       indent, in, n, loop, body, tests, in + (two ? "  " : ""), fail, two ? dead_skip("c", body) : std::string());
  }

  // Inline: g joins `not` n too (an earlier one than the seed's), so this match is found there.
  std::string joins_code(const Terminal& t, std::uint16_t n, const std::string& indent, const char* fail) {
    std::string in = indent + "  ";
    return fmt::format("{0}if (acc_{2}) {{  // g at the `not` at level {2}\n{1}const V* const was = r[{2}];\n{1}r[{2}] = g;\n"
                       "{1}const bool joins = {3};\n{1}r[{2}] = was;\n{1}if (joins) {4};\n{0}}}\n",
                       indent, in, n, negation_tests(t, n), fail);
  }

  struct Check {
    std::set<std::uint16_t> deps;
    std::string code;          // a condition that must hold
    int negation = -1;         // or the `not` at this level must not match...
    bool joins = false;        // ...or (with joins) g must not join it
    bool done = false;
  };

  // The checks of terminal t's match, each with the levels it reads, for a search seeded at
  // `seed` (kNoSeed: none, the whole join).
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
        first.negation = l;
        first.joins = true;
        out.push_back(std::move(first));
      }
      c.negation = l;
      out.push_back(std::move(c));
    }
    return out;
  }

  // The checks the levels in `bound` allow, not yet made; `negations` false: the `not`s wait (a
  // memo's tuples do not depend on them).
  std::string ready(const Terminal& t, std::vector<Check>& cs, const std::set<std::uint16_t>& bound, const std::string& indent,
                    const char* fail, bool negations = true) {
    std::string s;
    for (Check& c : cs) {
      if (c.done || !std::includes(bound.begin(), bound.end(), c.deps.begin(), c.deps.end())) continue;
      if (!negations && c.negation >= 0) continue;
      c.done = true;
      auto n = static_cast<std::uint16_t>(c.negation);
      if (c.negation < 0) s += fmt::format("{}if (!({})) {};\n", indent, c.code, fail);
      else if (c.joins) s += joins_code(t, n, indent, fail);
      else s += blocked_code(t, n, indent, fail);
    }
    return s;
  }

  // The tuples of t's memo given the levels in `bound`: an index probe on every memo field an
  // equality ties to a bound level, else all of them. Opens a loop with the tuple's facts in T,
  // its body at `in` (`close` ends it); skips the tuples that hold the seed (a seed outside the
  // memo: those matches are the memo seed's to make).
  std::string memo_candidates(const Terminal& t, std::uint16_t seed, const std::set<std::uint16_t>& bound, const std::string& indent,
                              std::string& in, std::string& close) {
    auto by_field = probe_values(t, [&](std::uint16_t x) { return t.in_memo[x]; }, bound);
    std::string s;
    if (by_field.empty()) {
      s = fmt::format("{0}for (std::uint32_t t : m.tuples({1})) {{\n", indent, slot(static_cast<std::uint32_t>(t.memo)));
      in = indent + "  ";
      close = indent + "}\n";
    } else {
      IndexSpec spec{AlphaId{}, t.memo, {}};
      std::vector<std::pair<std::uint16_t, std::string>> probe;
      for (const auto& [at, value] : by_field) spec.fields.push_back(at), probe.emplace_back(at.second, value);
      std::uint32_t idx = index_of(std::move(spec));
      s = fmt::format("{0}if (const fas::JoinBucket* b_t = m.find({1}, {2}))\n{0}  for (std::uint32_t t : *b_t) {{\n", indent,
                      slot(idx), key_code(probe));
      in = indent + "    ";
      close = indent + "  }\n";
    }
    s += fmt::format("{}const std::uint32_t* const T = m.tuple(t);\n", in);
    std::string holds;
    std::uint16_t arity = rs_.alpha(t.levels[seed].alpha).arity;
    for (std::uint16_t l = 0; l < t.levels.size(); ++l)
      if (t.in_memo[l] && rs_.alpha(t.levels[l].alpha).arity == arity) holds += fmt::format("{}T[{}] == seed", holds.empty() ? "" : " || ", l);
    if (!holds.empty()) s += fmt::format("{}if ({}) continue;\n", in, holds);
    return s;
  }

  // pos_T_S (a fact arrived at positive level S: the new matches it makes), neg_T_S (a fact g
  // joins `not` S: the matches, in the memories without g, it blocks now or blocked until now),
  // init_T (no seed: the terminal's whole join, every match in the memories now; what a
  // recomputing matcher runs at each ask, and a terminal with no positive level at creation).
  // A seed function's shape and its parameter table.
  struct SeedCall {
    std::uint32_t shape;
    std::string table;
  };

  // A terminal's whole join, and the memories that, empty, leave it no match: the alphas of its
  // positive levels that some rule changes, each once (the others' facts are there from the start).
  struct WholeJoin {
    SeedCall call;
    std::vector<AlphaId> guards;
  };
  std::vector<AlphaId> guards(const Terminal& t) const {
    std::vector<AlphaId> out;
    for (const Level& lv : t.levels) {
      std::optional<Head> h = head(lv.alpha);
      bool changed = !h || changed_by_.count(*h);
      if (!lv.negated && changed && std::find(out.begin(), out.end(), lv.alpha) == out.end()) out.push_back(lv.alpha);
    }
    return out;
  }

  // The function is one of shape_texts_ (generated when its shape is new).
  SeedCall seed_function(std::size_t ti, std::uint16_t seed) {
    const Terminal& t = terminals_[ti];
    auto L = static_cast<std::uint16_t>(t.levels.size());
    bool neg_seed = seed != kNoSeed && t.levels[seed].negated;
    params_now_.clear();
    std::string rule = t.rule ? slot(*t.rule) : "FASC_GOAL_RULE";
    std::string s;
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
          s += fmt::format("  const bool acc_{} = kTests[{}](g);\n", l, slot(t.levels[l].alpha.value));
    std::vector<Check> cs = checks(ti, seed);
    // With a memo (never for a `not`'s seed, whose matches are found as without one): a seed in
    // the memo joins the memo's other levels first and files the tuple, then the levels outside;
    // a seed outside joins the memo's tuples as one level.
    const bool memo = t.memo >= 0 && seed != kNoSeed && !neg_seed;
    const bool seed_in_memo = memo && t.in_memo[seed];
    bool memo_filed = !seed_in_memo;
    bool memo_joined = false;  // a seed outside: the memo's tuples are bound
    if (memo && !seed_in_memo)
      for (Check& c : cs)  // what the memo's tuples met when they were filed
        if (c.negation < 0 && std::all_of(c.deps.begin(), c.deps.end(), [&](std::uint16_t l) { return t.in_memo[l]; })) c.done = true;
    s += ready(t, cs, bound, "  ", "return", memo_filed);
    std::string close;
    std::string indent = "  ";
    constexpr int kMemoLevel = -2;
    for (;;) {
      std::set<std::uint16_t> probe_bound;
      for (std::uint16_t b : bound)
        if (!t.levels[b].negated || b == seed) probe_bound.insert(b);
      auto ties_to_bound = [&](std::uint16_t l) {
        int ties = 0;
        for (const Eq& e : t.eqs) ties += (e.b == l && probe_bound.count(e.a)) || (e.a == l && probe_bound.count(e.b));
        return ties;
      };
      // Every field of level l a constant or tied to a bound level: at most one fact matches it
      // (the state is a set), so it only checks what is bound.
      auto determined = [&](std::uint16_t l) {
        const AlphaNode& a = rs_.alpha(t.levels[l].alpha);
        for (std::uint16_t f = 0; f < a.arity; ++f) {
          bool known = std::any_of(a.consts.begin(), a.consts.end(), [&](const ConstTest& c) { return c.field == f; });
          for (const Eq& e : t.eqs)
            known = known || (e.b == l && e.fb == f && probe_bound.count(e.a)) || (e.a == l && e.fa == f && probe_bound.count(e.b));
          if (!known) return false;
        }
        return true;
      };
      // The next level: the unbound positive one most tied to the bound ones (the first such); a
      // seed in the memo takes the memo's levels first, one outside takes the memo as one. A
      // whole join takes a determined level first (`(Controller Free)`, `(Ready ?r)` once ?r is bound):
      // a check, made before the levels it would otherwise wait behind multiply the partial matches.
      int best = -1, best_ties = -1;
      for (std::uint16_t l = 0; l < L; ++l) {
        if (t.levels[l].negated || bound.count(l)) continue;
        if (memo && !memo_filed && !t.in_memo[l]) continue;
        if (memo && !seed_in_memo && t.in_memo[l]) continue;
        if (in_full_ && determined(l)) {
          best = l;
          break;
        }
        if (in_full_ && probe_bound.empty()) {
          // With none determined, a whole join starts at the condition the most rules change:
          // a resource every firing takes and gives back (a robot's `(Ready ?r)`), few facts and
          // often none free, where the first condition in the rule's order may be the many parts
          // held (`(Has ?r ?u ?a)`, each then tested against `Ready`). Pump-gearbox -1.2%.
          std::optional<Head> h = head(t.levels[l].alpha);
          int turnover = h && changed_by_.count(*h) ? static_cast<int>(changed_by_.at(*h)) : 0;
          if (turnover > best_ties) best = l, best_ties = turnover;
          continue;
        }
        int ties = ties_to_bound(l);
        if (ties > best_ties) best = l, best_ties = ties;
      }
      if (memo && !seed_in_memo && !memo_joined) {
        int ties = 0;
        for (std::uint16_t l = 0; l < L; ++l)
          if (t.in_memo[l]) ties += ties_to_bound(l);
        if (ties > best_ties) best = kMemoLevel, best_ties = ties;
      }
      if (best == -1 && !memo_filed) {
        // Every level of the memo bound: the tuple is filed; the `not`s waited for it.
        s += fmt::format("{}memo_add(m, {}, F, {}u, r);\n", indent, slot(static_cast<std::uint32_t>(t.memo)), L);
        memo_filed = true;
        s += ready(t, cs, bound, indent, "continue");
        continue;
      }
      if (best == -1) break;
      if (best == kMemoLevel) {
        std::string in, end;
        s += memo_candidates(t, seed, probe_bound, indent, in, end);
        for (std::uint16_t l = 0; l < L; ++l) {
          if (!t.in_memo[l]) continue;
          s += fmt::format("{0}r[{1}] = m.row(T[{1}]);\n{0}F[{1}] = T[{1}];\n", in, l);
          bound.insert(l);
        }
        memo_joined = true;
        s += ready(t, cs, bound, in, "continue");
        close = end + close;
        indent = in;
        continue;
      }
      auto l = static_cast<std::uint16_t>(best);
      std::string var = fmt::format("c{}", l);
      std::string loop = candidates(t, l, probe_bound, var, indent, "m");
      bool two = loop.find("\n") != loop.size() - 1;
      s += loop;
      std::string in = indent + (two ? "    " : "  ");
      // A match with the seed at several levels is made by the seed at the first; with a memo,
      // by the seed at the memo's first such level if there is one (the memo's seeds then take
      // the seed at any level outside it).
      bool skip = !neg_seed && seed != kNoSeed && l < seed;
      if (memo && seed_in_memo && !t.in_memo[l]) skip = false;
      if (skip) s += fmt::format("{}if ({} == seed) continue;\n", in, var);
      if (two) s += dead_skip(var, in);
      s += fmt::format("{0}r[{1}] = m.row({2});\n{0}F[{1}] = {2};\n", in, l, var);
      bound.insert(l);
      s += ready(t, cs, bound, in, "continue", memo_filed);
      close = fmt::format("{}}}\n", indent + (two ? "  " : "")) + close;
      indent = in;
    }
    std::string levels = fmt::format("{}u", L);
    if (neg_seed)
      s += fmt::format("{0}if (gain) m.found({1}, F, {2});\n{0}else m.lose({1}, F, {2});\n", indent, rule, levels);
    else s += fmt::format("{}m.found({}, F, {});\n", indent, rule, levels);
    s += close;
    // The function: one a shape (the same text once the ids are parameters).
    const char* args = seed == kNoSeed ? "fasc_native::Matcher& m"
                       : neg_seed      ? "fasc_native::Matcher& m, const V* g, bool gain"
                                       : "fasc_native::Matcher& m, std::uint32_t seed";
    std::string key = std::string(args) + "\n" + s;
    auto [it, added] = shapes_.emplace(key, static_cast<std::uint32_t>(shapes_.size()));
    if (added)
      shape_texts_.push_back(fmt::format("// {} (and every rule of its shape): {}\n"
                                         "[[gnu::noinline]] void shape_{}({}, [[maybe_unused]] const std::uint32_t* p) {{\n{}}}\n\n",
                                         t.label, seed == kNoSeed ? "its whole join (recomputing; and at creation, for a rule of `not`s alone)"
                                                  : neg_seed     ? fmt::format("a fact g joins the `not` at level {}", seed)
                                                                 : fmt::format("a fact arrives at level {}", seed),
                                         it->second, args, s));
    std::string table = fmt::format("kP_{}_{}", ti, seed == kNoSeed ? std::string("init") : std::to_string(seed));
    std::string values;
    for (std::uint32_t v : params_now_) values += fmt::format("{}u, ", v);
    if (params_now_.empty()) values = "0u";
    params_ += fmt::format("constexpr std::uint32_t {}[] = {{{}}};  // {}\n", table, values, t.label);
    return {it->second, table};
  }

  // Alpha a's tests of a fact x, but those in `known` (made by the caller already); empty: none.
  std::string alpha_cond(std::size_t a, std::span<const ConstTest> known = {}) const {
    const AlphaNode& n = rs_.alphas[a];
    std::string cond;
    for (const ConstTest& c : n.consts) {
      if (std::find(known.begin(), known.end(), c) != known.end()) continue;
      cond += fmt::format("{}x[{}].kind == {} && x[{}].bits == static_cast<std::int64_t>(0x{:x}ull)", cond.empty() ? "" : " && ",
                          c.field, static_cast<int>(c.value.kind()), c.field, value_bits(c.value));
    }
    for (const SameTest& t : n.sames) cond += fmt::format("{}x[{}] == x[{}]", cond.empty() ? "" : " && ", t.a, t.b);
    return cond;
  }

  std::string alpha_tests() const {
    std::string s;
    for (std::size_t a = 0; a < rs_.alphas.size(); ++a) {
      std::string cond = alpha_cond(a);
      s += fmt::format("[[maybe_unused]] bool test_{}([[maybe_unused]] const V* x) {{ return {}; }}\n", a, cond.empty() ? "true" : cond);
    }
    s += fmt::format("[[maybe_unused]] bool (*const kTests[])(const V*) = {{");
    for (std::size_t a = 0; a < rs_.alphas.size(); ++a) s += fmt::format("{}test_{}", a ? ", " : "", a);
    if (rs_.alphas.empty()) s += "nullptr";
    return s + "};\n\n";
  }

  std::string filters() const {
    std::string s;
    for (const auto& [code, id] : filters_)
      s += fmt::format("bool filter_{}(const V* const* r) {{ return {}; }}\n", id, code);
    return s + "\n";
  }

  // accept()'s code for the alphas of one arity whose field 0 is `head` (ascending), that test
  // made already. Where many of them also test another field for a constant (rules that differ
  // in a pattern's second constant: `(part ?p kind7 ?s)`), a switch on that field picks the few a
  // fact can pass, as the interpreter's alpha groups do; testing each in turn made a 10,000-rule
  // set's accept() 10,000 tests a fact, one function GCC spent 15 minutes on. Each alpha's code
  // makes only the tests its switches have not. The alphas passed go out in ascending order.
  std::string accept_group(const ConstTest& head, const std::vector<std::uint32_t>& group) const {
    constexpr std::size_t kSplitAt = 4;
    auto line = [&](std::uint32_t a, std::span<const ConstTest> known, int indent) {
      std::string cond = alpha_cond(a, known);
      if (cond.empty()) return fmt::format("{:{}}out[n++] = {};\n", "", indent, a);
      return fmt::format("{:{}}if ({}) out[n++] = {};\n", "", indent, cond, a);
    };
    const ConstTest known_head[] = {head};
    // The field (not 0) that most of them test for a constant.
    std::map<std::uint16_t, std::size_t> tested;
    for (std::uint32_t a : group)
      for (const ConstTest& c : rs_.alphas[a].consts)
        if (c.field != 0) ++tested[c.field];
    auto best = std::max_element(tested.begin(), tested.end(), [](auto& x, auto& y) { return x.second < y.second; });
    std::string s;
    if (group.size() < kSplitAt || best == tested.end() || best->second < kSplitAt) {
      for (std::uint32_t a : group) s += line(a, known_head, 10);
      return s;
    }
    const std::uint16_t field = best->first;
    std::map<std::pair<int, std::uint64_t>, std::pair<ConstTest, std::vector<std::uint32_t>>> by_value;  // (kind, bits) ->
    std::vector<std::uint32_t> others;
    for (std::uint32_t a : group) {
      const auto& cs = rs_.alphas[a].consts;
      auto c = std::find_if(cs.begin(), cs.end(), [&](const ConstTest& t) { return t.field == field; });
      if (c == cs.end()) others.push_back(a);
      else by_value.try_emplace({static_cast<int>(c->value.kind()), value_bits(c->value)}, *c, std::vector<std::uint32_t>{})
               .first->second.second.push_back(a);
    }
    if (!others.empty()) s += "          const std::uint32_t first = n;\n";
    for (auto it = by_value.begin(); it != by_value.end();) {
      int kind = it->first.first;
      s += fmt::format("          if (x[{0}].kind == {1}) switch (static_cast<std::uint64_t>(x[{0}].bits)) {{  // by field {0}\n", field, kind);
      for (; it != by_value.end() && it->first.first == kind; ++it) {
        s += fmt::format("            case 0x{:x}ull:\n", it->first.second);
        const ConstTest known[] = {head, it->second.first};
        for (std::uint32_t a : it->second.second) s += line(a, known, 14);
        s += "              break;\n";
      }
      s += "            default: break;\n          }\n";
    }
    for (std::uint32_t a : others) s += line(a, known_head, 10);
    // The two parts' alphas back in ascending order (a fact passes few of them).
    if (!others.empty())
      s += "          for (std::uint32_t j = first + 1; j < n; ++j)\n"
           "            for (std::uint32_t k = j; k > first && out[k - 1] > out[k]; --k) std::swap(out[k - 1], out[k]);\n";
    return s;
  }

  // Per alpha: its memory and indexes in (in_A) and out (out_A), and the seeds a fact of it
  // starts; then the discrimination of a fact to the alphas it passes.
  std::string alpha_code() {
    std::string s;
    std::vector<std::vector<std::uint32_t>> alpha_indexes(rs_.alphas.size());
    std::vector<std::vector<std::uint32_t>> memo_indexes(memo_terminal_.size());
    for (std::size_t i = 0; i < indexes_.size(); ++i) {
      if (indexes_[i].memo >= 0) memo_indexes[static_cast<std::size_t>(indexes_[i].memo)].push_back(static_cast<std::uint32_t>(i));
      else alpha_indexes[indexes_[i].alpha.index()].push_back(static_cast<std::uint32_t>(i));
    }
    // Tables, not code: the fields each index is keyed on; per alpha its indexes and the seeds a
    // fact of it starts (so a rule set's size adds data, and only its shapes add functions).
    std::string fields, levels, specs, pos, neg, alphas, memo_ix, memos;
    std::size_t nfields = 0, npos = 0, nneg = 0;
    std::vector<std::vector<std::uint32_t>> alpha_extremes(rs_.alphas.size());
    for (std::size_t i = 0; i < extremes_.size(); ++i) alpha_extremes[extremes_[i].first.index()].push_back(static_cast<std::uint32_t>(i));
    for (const IndexSpec& spec : indexes_) {
      specs += fmt::format("    {{{}u, {}u}},\n", nfields, nfields + spec.fields.size());
      for (auto [l, f] : spec.fields) fields += fmt::format("{}u, ", f), levels += fmt::format("{}u, ", l), ++nfields;
    }
    std::size_t nmemo_ix = 0, nmemo_levels = 0;
    std::string memo_levels;
    for (std::size_t k = 0; k < memo_terminal_.size(); ++k) {
      const std::vector<std::uint32_t>& m = memo_indexes[k];
      const Terminal& t = terminals_[memo_terminal_[k]];
      std::size_t levels0 = nmemo_levels;
      for (std::size_t l = 0; l < t.in_memo.size(); ++l)
        if (t.in_memo[l]) memo_levels += fmt::format("{}u, ", l), ++nmemo_levels;
      memos += fmt::format("    {{{}u, {}u, {}u, {}u}},\n", nmemo_ix, nmemo_ix + m.size(), levels0, nmemo_levels);
      for (std::uint32_t i : m) memo_ix += fmt::format("{}u, ", i), ++nmemo_ix;
      max_memo_keys_ = std::max(max_memo_keys_, m.size());
    }
    // Per alpha, its memory's upkeep as straight-line code: the alpha, then each index with its
    // key computed from the fact's fields inline, then each extreme; those a whole join reads
    // first (all a recomputing matcher keeps), the others only when the matcher keeps its
    // matches. The ids come from the alpha's table (kA_a), so alphas whose upkeep reads the same
    // fields share one pair of functions (io_in_K, io_out_K): a rule set's size adds tables, its
    // shapes functions.
    std::map<std::string, std::uint32_t> io_shapes;
    std::string io_texts, io_tables, io;
    for (std::size_t a = 0; a < rs_.alphas.size(); ++a) {
      std::size_t pos0 = npos, neg0 = nneg;
      std::stable_partition(alpha_indexes[a].begin(), alpha_indexes[a].end(), [&](std::uint32_t i) { return index_in_full_[i]; });
      std::stable_partition(alpha_extremes[a].begin(), alpha_extremes[a].end(), [&](std::uint32_t i) { return extremes_in_full_[i]; });
      std::string table = fmt::format("{}u, ", a), in_full, in_more, out_full, out_more;
      std::uint32_t k = 1;
      for (std::uint32_t i : alpha_indexes[a]) {
        std::string key = "0";
        for (auto [l, f] : indexes_[i].fields) key = fmt::format("key({}, x[{}])", key, f);
        (index_in_full_[i] ? in_full : in_more) += fmt::format("  m.index_add(p[{}], {}, f);\n", k, key);
        (index_in_full_[i] ? out_full : out_more) += fmt::format("  m.index_erase(p[{}], {}, f);\n", k, key);
        table += fmt::format("{}u, ", i), ++k;
      }
      // A recomputing matcher's extremes would read a dead fact's value: a fact of this alpha is
      // pinned, never held dead (Matcher::pin).
      if (std::any_of(alpha_extremes[a].begin(), alpha_extremes[a].end(), [&](std::uint32_t i) { return extremes_in_full_[i]; }))
        in_full += "  m.pin(f);\n";
      for (std::uint32_t i : alpha_extremes[a]) {
        (extremes_in_full_[i] ? in_full : in_more) += fmt::format("  m.extremes_add(p[{}], x[{}]);\n", k, extremes_[i].second);
        (extremes_in_full_[i] ? out_full : out_more) += fmt::format("  m.extremes_remove(p[{}], x[{}]);\n", k, extremes_[i].second);
        table += fmt::format("{}u, ", i), ++k;
      }
      auto body = [](const std::string& full, const std::string& more) {
        return more.empty() ? full : full + "  if (m.recomputes()) return;\n" + more;
      };
      std::string in = "  m.alpha_add(p[0], f);\n" + body(in_full, in_more), out = body(out_full, out_more);
      auto [it, added] = io_shapes.emplace(in + '\0' + out, static_cast<std::uint32_t>(io_shapes.size()));
      if (added)
        io_texts += fmt::format(
            "void io_in_{0}(fasc_native::Matcher& m, std::uint32_t f, [[maybe_unused]] const V* x, const std::uint32_t* p) {{\n{1}}}\n"
            "void io_out_{0}(fasc_native::Matcher& m, [[maybe_unused]] std::uint32_t f, [[maybe_unused]] const V* x,\n"
            "              [[maybe_unused]] const std::uint32_t* p) {{\n{2}}}\n",
            it->second, in, out);
      io_tables += fmt::format("constexpr std::uint32_t kA_{}[] = {{{}}};\n", a, table);
      io += fmt::format("    {{io_in_{0}, io_out_{0}, kA_{1}}},\n", it->second, a);
      for (const SeedCall& c : pos_[a]) pos += fmt::format("    {{shape_{}, {}}},\n", c.shape, c.table), ++npos;
      for (const SeedCall& c : neg_[a]) neg += fmt::format("    {{shape_{}, {}}},\n", c.shape, c.table), ++nneg;
      alphas += fmt::format("    {{test_{}, {}u, {}u, {}u, {}u}},\n", a, pos0, npos, neg0, nneg);
    }
    s += "struct Range {\n  std::uint32_t begin, end;\n};\n";
    s += fmt::format("const std::array<std::uint16_t, {}> kKeyFields = {{{}}};\n", nfields, fields);
    s += fmt::format("[[maybe_unused]] const std::array<std::uint16_t, {}> kKeyLevels = {{{}}};  // a memo index's\n", nfields, levels);
    s += fmt::format("const std::array<Range, {}> kIndexFields = {{{{\n{}}}}};\n", indexes_.size(), specs);
    s += "struct PosCall {\n  void (*fn)(fasc_native::Matcher&, std::uint32_t, const std::uint32_t*);\n  const std::uint32_t* p;\n};\n"
         "struct NegCall {\n  void (*fn)(fasc_native::Matcher&, const V*, bool, const std::uint32_t*);\n  const std::uint32_t* p;\n};\n";
    s += fmt::format("const std::array<PosCall, {}> kPos = {{{{\n{}}}}};\n", npos, pos);
    s += fmt::format("const std::array<NegCall, {}> kNeg = {{{{\n{}}}}};\n", nneg, neg);
    s += "// A fact of an alpha into its memory, indexes and extremes (io_in_K), and out of them\n"
         "// (io_out_K; the memory itself left to alpha_remove_all), its ids from the alpha's kA_a.\n";
    s += io_texts + io_tables;
    s += "struct AlphaIO {\n  void (*in)(fasc_native::Matcher&, std::uint32_t, const V*, const std::uint32_t*);\n"
         "  void (*out)(fasc_native::Matcher&, std::uint32_t, const V*, const std::uint32_t*);\n  const std::uint32_t* p;\n};\n";
    s += fmt::format("const std::array<AlphaIO, {}> kAlphaIO = {{{{\n{}}}}};\n", rs_.alphas.size(), io);
    s += "struct AlphaCode {\n  bool (*test)(const V*);\n  std::uint32_t pos_begin, pos_end, neg_begin, neg_end;\n};\n";
    s += fmt::format("const std::array<AlphaCode, {}> kAlphas = {{{{\n{}}}}};\n\n", rs_.alphas.size(), alphas);
    s += "// A fact of alpha a: the seeds it starts.\n"
         "void alpha_pos(fasc_native::Matcher& m, std::uint32_t a, std::uint32_t f) {\n"
         "  for (std::uint32_t k = kAlphas[a].pos_begin; k < kAlphas[a].pos_end; ++k) kPos[k].fn(m, f, kPos[k].p);\n}\n"
         "void alpha_neg(fasc_native::Matcher& m, std::uint32_t a, const V* g, bool gain) {\n"
         "  for (std::uint32_t k = kAlphas[a].neg_begin; k < kAlphas[a].neg_end; ++k) kNeg[k].fn(m, g, gain, kNeg[k].p);\n}\n\n";
    // Memos: per memo its indexes and its levels; a tuple (the facts at its levels) filed under
    // each index, keyed on the index's (level, field)s.
    s += "struct Memo {\n  std::uint32_t ix_begin, ix_end, levels_begin, levels_end;\n};\n";
    s += fmt::format("[[maybe_unused]] const std::array<Memo, {}> kMemos = {{{{\n{}}}}};\n", memo_terminal_.size(), memos);
    s += fmt::format("[[maybe_unused]] const std::array<std::uint16_t, {}> kMemoLevels = {{{}}};\n", nmemo_levels, memo_levels);
    s += fmt::format("[[maybe_unused]] const std::array<std::uint32_t, {}> kMemoIndexes = {{{}}};\n", nmemo_ix, memo_ix);
    s += fmt::format("constexpr std::uint32_t kMemoKeys = {};\n", max_memo_keys_);
    s += fmt::format("constexpr std::uint32_t kLevels = {};\n", max_levels());
    s += "// A tuple of `memo`: the facts F holds at its levels (F's others are the last match's).\n"
         "[[maybe_unused]] void memo_add(fasc_native::Matcher& m, std::uint32_t memo, const std::uint32_t* F, std::uint32_t levels, const V* const* r) {\n"
         "  std::array<std::uint32_t, kLevels> T;\n  T.fill(FASC_NO_FACT);\n"
         "  for (std::uint32_t k = kMemos[memo].levels_begin; k < kMemos[memo].levels_end; ++k) T[kMemoLevels[k]] = F[kMemoLevels[k]];\n"
         "  std::array<std::uint32_t, kMemoKeys + 1> index;\n  std::array<std::uint64_t, kMemoKeys + 1> keys;\n  std::uint32_t n = 0;\n"
         "  for (std::uint32_t k = kMemos[memo].ix_begin; k < kMemos[memo].ix_end; ++k, ++n) {\n"
         "    std::uint32_t i = kMemoIndexes[k];\n    std::uint64_t h = 0;\n"
         "    for (std::uint32_t j = kIndexFields[i].begin; j < kIndexFields[i].end; ++j) h = key(h, r[kKeyLevels[j]][kKeyFields[j]]);\n"
         "    index[n] = i;\n    keys[n] = h;\n  }\n"
         "  m.memo_add(memo, T.data(), levels, index.data(), keys.data(), n);\n}\n\n";
    // Discrimination: by arity, then by field 0's constant (a switch per kind, which the compiler
    // makes a jump table or a search tree: a sorted table's equal_range was 3% of a node), then
    // the rest.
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
      by_head[n.arity].push_back({{static_cast<int>(head->value.kind()), value_bits(head->value)}, static_cast<std::uint32_t>(a)});
    }
    max_arity_ = max_arity;
    std::set<std::uint16_t> arities;
    for (auto& [ar, v] : by_head) {
      std::sort(v.begin(), v.end());
      arities.insert(ar);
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
      if (auto heads = by_head.find(ar); heads != by_head.end()) {
        // Sorted by (kind, bits): one switch per kind, one case per constant.
        const auto& v = heads->second;
        for (std::size_t i = 0; i < v.size();) {
          int kind = v[i].first.first;
          s += fmt::format("      if (x[0].kind == {}) switch (static_cast<std::uint64_t>(x[0].bits)) {{\n", kind);
          for (; i < v.size() && v[i].first.first == kind;) {
            std::uint64_t bits = v[i].first.second;
            s += fmt::format("        case 0x{:x}ull: {{\n", bits);
            std::vector<std::uint32_t> group;
            for (; i < v.size() && v[i].first.first == kind && v[i].first.second == bits; ++i) group.push_back(v[i].second);
            const auto& cs = rs_.alphas[group[0]].consts;
            s += accept_group(*std::find_if(cs.begin(), cs.end(), [](const ConstTest& c) { return c.field == 0; }), group);
            s += "          break;\n        }\n";
          }
          s += "        default: break;\n      }\n";
        }
      }
      if (rest.count(ar))
        s += fmt::format("      for (std::uint32_t a : kRest{})\n        if (kAlphas[a].test(x)) out[n++] = a;\n", ar);
      s += "      break;\n    }\n";
    }
    s += "    default: break;\n  }\n  return n;\n}\n\n";
    return s;
  }

  // Per rule, its firing's right-hand side as straight-line code: the fields of its adds, then of
  // its actions, then its computed delay, each expression inlined; at the first that cannot be
  // computed it gives up (the host's interpreter then reports that one, as it would have).
  // Constants are read from the rule's table (kC_R, R its index), so rules whose right-hand
  // sides differ only in constants share one function.
  std::string firings() const {
    std::map<std::string, std::size_t> ids;
    std::string fns, tables;
    std::string table = "struct Fire {\n  int (*fn)(const V* const*, const V*, V*, V*);\n  const V* c;\n};\nconst Fire kFire[] = {";
    for (std::size_t k = 0; k < rs_.rules.size(); ++k) {
      const Rule& rule = rs_.rules[k];
      std::vector<std::string> consts;
      std::string body;
      std::size_t i = 0;
      for (const auto* ts : {&rule.adds, &rule.actions})
        for (const Template& t : *ts)
          for (ExprId e : t.fields)
            body += fmt::format("  x = {};\n  if (!x.ok()) return 0;\n  out[{}] = x.value;\n", expr_code(e, &consts), i++);
      if (rule.delay.kind == Delay::Kind::Expr)
        body += fmt::format("  x = {};\n  if (!x.ok()) return 0;\n  *delay = x.value;\n", expr_code(rule.delay.expr, &consts));
      auto [it, added] = ids.emplace(body, ids.size());
      if (added)
        fns += fmt::format("int fire_{}([[maybe_unused]] const V* const* r, [[maybe_unused]] const V* c, [[maybe_unused]] V* out,\n"
                           "           [[maybe_unused]] V* delay) {{\n  [[maybe_unused]] R x;\n{}  return 1;\n}}\n",
                           it->second, body);
      std::string c = "nullptr";
      if (!consts.empty()) {
        tables += fmt::format("const V kC_{}[] = {{{}}};\n", k, fmt::join(consts, ", "));
        c = fmt::format("kC_{}", k);
      }
      table += fmt::format("{}{{fire_{}, {}}}", k ? ", " : "", it->second, c);
    }
    if (rs_.rules.empty()) table += "{nullptr, nullptr}";
    return fns + tables + table + "};\n\n";
  }

  std::string header() const {
    return fmt::format(
        "// Generated by fasc {} (fasc compile --native): the matcher of rule set `{}`, specialised to\n"
        "// its network. Do not edit; generate it again from the rule files.\n"
        "#include <algorithm>\n#include <array>\n#include <cstdint>\n#include <span>\n\n#include \"fasc_native_support.h\"\n\n",
        kVersion, name_);
  }

  std::size_t max_levels() const {
    std::size_t levels = 1;
    for (const Terminal& t : terminals_) levels = std::max(levels, t.levels.size());
    return levels;
  }

  std::string entry() {
    std::string s;
    std::size_t levels = max_levels();
    s += fmt::format("constexpr std::uint32_t kMaxArity = {}, kMaxAccept = {};\n\n", max_arity_, max_accept_);
    // Per terminal its whole join, for a recomputing matcher: the ordinary rules', the
    // unconditional rules', the goal's.
    // Each with its guards (WholeJoin), which whole_join() looks at first.
    std::string ordinary, periodic, goal, guards;
    std::size_t nordinary = 0, nperiodic = 0;
    for (std::size_t t = 0; t < terminals_.size(); ++t) {
      const WholeJoin& w = full_[t];
      std::string list;
      for (AlphaId a : w.guards) list += fmt::format("{}u, ", a.value);
      if (!w.guards.empty()) guards += fmt::format("constexpr std::uint32_t kG_{}[] = {{{}}};  // {}\n", t, list, terminals_[t].label);
      std::string full = fmt::format("{{shape_{}, {}, {}, {}u}}", w.call.shape, w.call.table,
                                     w.guards.empty() ? std::string("nullptr") : fmt::format("kG_{}", t), w.guards.size());
      if (!terminals_[t].rule) goal = fmt::format("  whole_join(m, Full{});\n", full);
      else if (rs_.rules[*terminals_[t].rule].unconditional) periodic += "    " + full + ",\n", ++nperiodic;
      else ordinary += "    " + full + ",\n", ++nordinary;
    }
    s += "struct Full {\n  void (*fn)(fasc_native::Matcher&, const std::uint32_t*);\n  const std::uint32_t* p;\n"
         "  const std::uint32_t* guards;  // alphas: one empty, the join has no match\n  std::uint32_t nguards;\n};\n";
    s += guards;
    s += "// A terminal's whole join, unless one of its guards' memories is empty (then it has no match,\n"
         "// and a join would find that out only after looping over the levels before).\n"
         "void whole_join(fasc_native::Matcher& m, const Full& f) {\n"
         "  for (std::uint32_t i = 0; i < f.nguards; ++i)\n"
         "    if (m.items(f.guards[i]).empty()) return;\n"
         "  f.fn(m, f.p);\n}\n";
    s += fmt::format("const std::array<Full, {}> kFull = {{{{\n{}}}}};\n", nordinary, ordinary);
    s += fmt::format("const std::array<Full, {}> kFullPeriodic = {{{{\n{}}}}};\n\n", nperiodic, periodic);
    s += "void* create(const fasc_native_host* host, std::uint32_t flags) {\n";
    s += fmt::format("  auto* m = new fasc_native::Matcher(*host, {}u, {}u, {}u, {}u, {}u, kMemoKeys);\n", levels, rs_.alphas.size(),
                     indexes_.size(), extremes_.size(), memo_terminal_.size());
    s += "  if (flags & FASC_NATIVE_RECOMPUTE) {\n    m->recompute();\n    return m;\n  }\n";
    for (const SeedCall& c : inits_) s += fmt::format("  shape_{}(*m, {});\n", c.shape, c.table);
    s += "  return m;\n}\n";
    s += "void destroy(void* p) { delete static_cast<fasc_native::Matcher*>(p); }\n";
    // A fact into and out of its memories and indexes, without its matches: the part of a fact's
    // coming and going that undoing it repeats (the log puts the matches back).
    s += "void memories_in(fasc_native::Matcher& m, const std::uint32_t* acc, std::uint32_t n, std::uint32_t f, const V* x) {\n"
         "  for (std::uint32_t i = 0; i < n; ++i) kAlphaIO[acc[i]].in(m, f, x, kAlphaIO[acc[i]].p);\n}\n"
         "void memories_out(fasc_native::Matcher& m, const std::uint32_t* acc, std::uint32_t n, std::uint32_t f, const V* x) {\n"
         "  for (std::uint32_t i = 0; i < n; ++i) kAlphaIO[acc[i]].out(m, f, x, kAlphaIO[acc[i]].p);\n"
         "  m.alpha_remove_all(f);\n}\n"
         "// f out of every memory it is in, its indexes and extremes first, in one walk (when the\n"
         "// alphas it was in are not needed after).\n"
         "void memories_out_all(fasc_native::Matcher& m, std::uint32_t f, const V* x) {\n"
         "  m.alpha_remove_all(f, [&](std::uint32_t a) { kAlphaIO[a].out(m, f, x, kAlphaIO[a].p); });\n}\n";
    // Each entry point's common case (a search's held fact going or coming back) inline, its
    // other work in a function of its own: a fast path sharing a function with the slow one
    // pays the slow one's register saves at every call (14 instructions of a 30-instruction hold).
    s += "// The work of a fact coming or going that a held fact's is not (out of line: see above); a\n"
         "// matcher that keeps its matches takes it for an undone erase's memories too.\n"
         "[[gnu::noinline]] void come_new(fasc_native::Matcher& m, std::uint32_t f, std::uint32_t offset, std::uint32_t arity) {\n"
         "  if (m.dead(f)) memories_out_all(m, f, m.row(f));  // back elsewhere (not what the host does)\n"
         "  std::array<std::uint32_t, kMaxAccept> acc;\n"
         "  const V* x = m.store(f, offset);\n"
         "  memories_in(m, acc.data(), accept(x, arity, acc.data()), f, x);\n}\n"
         "[[gnu::noinline]] void go_out(fasc_native::Matcher& m, std::uint32_t f) {\n"
         "  memories_out_all(m, f, m.row(f));\n"
         "  m.forget(f);\n}\n"
         "// A recomputing matcher's fact coming (or coming back): a held one, dead in its memories, is\n"
         "// live again; else it goes into them.\n"
         "void come(fasc_native::Matcher& m, std::uint32_t f, std::uint32_t offset, std::uint32_t arity) {\n"
         "  if (m.held_at(f, offset)) return m.live_again(f);\n"
         "  come_new(m, f, offset, arity);\n}\n";
    s += "[[gnu::noinline]] void insert_kept(fasc_native::Matcher& m, std::uint32_t f, std::uint32_t offset, std::uint32_t arity) {\n"
         "  std::array<std::uint32_t, kMaxAccept> acc;\n"
         "  const V* x = m.store(f, offset);\n"
         "  std::uint32_t n = accept(x, arity, acc.data());\n"
         "  // The matches f blocks go first, found in the memories without it; then f goes in, and\n"
         "  // the matches it makes come.\n"
         "  for (std::uint32_t i = 0; i < n; ++i) alpha_neg(m, acc[i], x, false);\n"
         "  memories_in(m, acc.data(), n, f, x);\n"
         "  for (std::uint32_t i = 0; i < n; ++i) alpha_pos(m, acc[i], f);\n}\n"
         "void insert(void* p, std::uint32_t f, std::uint32_t offset, std::uint32_t arity) {\n"
         "  if (arity > kMaxArity) return;  // no condition has so many fields\n"
         "  auto& m = *static_cast<fasc_native::Matcher*>(p);\n"
         "  if (m.recomputes()) return come(m, f, offset, arity);\n"
         "  insert_kept(m, f, offset, arity);\n}\n";
    s += "[[gnu::noinline]] void erase_kept(fasc_native::Matcher& m, std::uint32_t f) {\n"
         "  const V* x = m.row(f);\n"
         "  std::array<std::uint32_t, kMaxAccept> acc;\n"
         "  std::uint32_t n = m.alphas_of(f, acc.data());\n"
         "  // f's matches go, then f; then the matches it blocked come, found in the memories without it.\n"
         "  m.drop_matches_of(f);\n"
         "  memories_out(m, acc.data(), n, f, x);\n"
         "  for (std::uint32_t i = 0; i < n; ++i) alpha_neg(m, acc[i], x, true);\n"
         "  m.forget(f);\n}\n"
         "void erase(void* p, std::uint32_t f, int hold) {\n"
         "  auto& m = *static_cast<fasc_native::Matcher*>(p);\n"
         "  if (!m.present(f)) return;\n"
         "  if (!m.recomputes()) return erase_kept(m, f);\n"
         "  if (hold && m.holds(f)) return m.hold(f);\n"
         "  go_out(m, f);\n}\n";
    s += "void keep_log(void* p) { static_cast<fasc_native::Matcher*>(p)->keep_log(); }\n"
         "std::uint64_t log_mark(const void* p) { return static_cast<const fasc_native::Matcher*>(p)->log_mark(); }\n"
         "// The undos: the log puts the matches back; f goes out of, or back into, its memories and indexes.\n"
         "void uninsert(void* p, std::uint32_t f, std::uint64_t mark, int hold) {\n"
         "  auto& m = *static_cast<fasc_native::Matcher*>(p);\n"
         "  m.rewind(mark);\n"
         "  if (!m.present(f)) return;\n"
         "  if (hold && m.holds(f)) return m.hold(f);\n"
         "  go_out(m, f);\n}\n"
         "void unerase(void* p, std::uint32_t f, std::uint32_t offset, std::uint32_t arity, std::uint64_t mark) {\n"
         "  auto& m = *static_cast<fasc_native::Matcher*>(p);\n"
         "  if (arity <= kMaxArity) {\n"
         "    if (m.recomputes()) come(m, f, offset, arity);\n"
         "    else come_new(m, f, offset, arity);  // (never dead: the log brings its matches back)\n"
         "  }\n"
         "  m.rewind(mark);\n}\n";
    s += "std::uint64_t goal_matches(void* p) {\n  auto& m = *static_cast<fasc_native::Matcher*>(p);\n"
         "  if (!m.recomputes()) return m.goal_matches();\n  m.collect();\n" + goal + "  return m.goal_matches();\n}\n";
    s += "const std::uint32_t* matches(void* p, int periodic, std::uint64_t* words) {\n"
         "  auto& m = *static_cast<fasc_native::Matcher*>(p);\n  m.collect();\n"
         "  for (const Full& f : periodic ? std::span<const Full>(kFullPeriodic) : std::span<const Full>(kFull)) whole_join(m, f);\n"
         "  *words = m.collected().size();\n  return m.collected().data();\n}\n";
    s += "int evaluate(std::uint32_t rule, const fasc_value* const* rows, fasc_value* out, fasc_value* delay) {\n"
         "  const Fire& f = kFire[rule];\n"
         "  return f.fn(reinterpret_cast<const V* const*>(rows), f.c, reinterpret_cast<V*>(out), reinterpret_cast<V*>(delay));\n}\n\n";
    // The rule set's bytes in string pieces (quicker to compile than a list): printable ones as
    // they are, the others as octal escapes (a digit after an escape escaped too, or it would
    // extend it). A 10,000-rule set's literal took GCC 10 s to read when every byte was escaped.
    s += "const char kFasb[] =\n";
    for (std::size_t i = 0; i < fasb_.size(); i += 64) {
      s += "    \"";
      bool escaped = false;
      for (std::size_t j = i; j < std::min(fasb_.size(), i + 64); ++j) {
        auto c = static_cast<unsigned char>(fasb_[j]);
        bool plain = c >= 0x20 && c < 0x7f && c != '"' && c != '\\' && c != '?' && !(escaped && c >= '0' && c <= '7');
        if (plain) s += static_cast<char>(c);
        else s += fmt::format("\\{:o}", c);
        escaped = !plain;
      }
      s += "\"\n";
    }
    if (fasb_.empty()) s += "    \"\"\n";
    s += ";\n\n";
    s += fmt::format(
        "const fasc_native_module kModule = {{\n    FASC_NATIVE_ABI, \"{}\", 0x{:x}ull, 0x{:x}ull,\n"
        "    reinterpret_cast<const unsigned char*>(kFasb), sizeof kFasb - 1, \"{}\",\n"
        "    create, destroy, insert, erase, keep_log, log_mark, uninsert, unerase, goal_matches, matches, evaluate}};\n\n}}  // namespace\n}}  // namespace fasc_rules_{}\n\n",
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
  std::map<std::pair<AlphaId, std::uint16_t>, std::uint32_t> extreme_ids_;
  std::vector<std::pair<AlphaId, std::uint16_t>> extremes_;  // the ordered fields ordered `not`s read
  std::map<std::string, std::uint32_t> filters_;  // a filter's code -> its function
  std::map<std::string, std::uint32_t> shapes_;   // a seed function's text -> its shape
  std::vector<std::string> shape_texts_;
  std::vector<std::uint32_t> params_now_;         // the ids of the function being generated
  std::string params_;                            // the parameter tables
  std::vector<std::vector<SeedCall>> pos_, neg_;  // per alpha: the seeds a fact of it starts
  std::vector<SeedCall> inits_;
  std::vector<WholeJoin> full_;  // per terminal: its whole join
  std::map<Head, std::size_t> changed_by_;  // per predicate: the rules that add or delete it
  // Generating a whole join; the indexes and extremes one reads (a recomputing matcher keeps
  // only those).
  bool in_full_ = false;
  std::vector<bool> index_in_full_, extremes_in_full_;
  std::size_t max_arity_ = 1, max_accept_ = 1;  // of the alphas; of the alphas of one arity
  std::vector<std::uint32_t> memo_terminal_;  // per memo: its terminal
  std::size_t max_memo_keys_ = 0;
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
