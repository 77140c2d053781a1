#include "explain/explain.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "match/eval.h"

namespace fas {

namespace {

constexpr std::array kOpText = {
#define FASC_EXPR_OP(e, text) std::string_view(text),
#include "detail/expr_ops.def"
#undef FASC_EXPR_OP
};

// One rule's (or the goal's) conditions and the names of its variables by where they are bound.
class Explainer {
 public:
  Explainer(const CompiledRules& rs, const WorkingMemory& wm, const PendingList& pending, const ExplainLimits& limits,
            NodeId terminal, const std::vector<VarInfo>* vars)
      : rs_(rs), wm_(wm), pending_(pending), limits_(limits) {
    for (NodeId n = rs.node(terminal).parent; n.valid() && rs.node(n).kind != NodeKind::Root; n = rs.node(n).parent)
      chain_.push_back(n);
    std::reverse(chain_.begin(), chain_.end());
    if (vars)
      for (const VarInfo& v : *vars) {
        // A delay lookup's duration, `delay (Time Robot ?r op1)`, has no name in the source.
        if (v.name == "$delay") names_.emplace(key(v.slot), Name{"<duration>", true});
        else names_.emplace(key(v.slot), Name{v.name.starts_with("?") ? v.name : "?" + v.name, false});
      }
    // The goal keeps no names: a field another condition or test reads is named by where it is.
    for (NodeId id : chain_) {
      const BetaNode& n = rs.node(id);
      for (const JoinTest& t : n.tests) name_slot(t.left);
      for (ExprId f : n.filters) name_slots(f);
    }
    facts_.assign(chain_.size(), FactId());
  }

  Explanation run(Explanation e) {
    for (std::size_t l = 0; l < chain_.size(); ++l) e.conditions.push_back(condition_text(l, false));
    step(0, e);
    e.cut = steps_ > limits_.max_steps;
    if (e.matches > 0) return e;
    e.held = best_;
    std::copy(best_facts_.begin(), best_facts_.end(), facts_.begin());
    for (std::size_t l = 0; l < best_; ++l) {
      if (!facts_[l].valid()) continue;
      auto fields = wm_.fields(facts_[l]);
      e.partial.emplace_back(fields.begin(), fields.end());
      const AlphaNode& a = rs_.alpha(rs_.node(chain_[l]).alpha);
      for (std::uint16_t f = 0; f < a.arity; ++f)
        if (auto it = names_.find(key({static_cast<std::uint16_t>(l), f})); it != names_.end() && !it->second.generated)
          e.bindings.emplace_back(it->second.text, wm_.fields(facts_[l])[f]);
    }
    if (best_ < chain_.size()) blame(best_, e);
    return e;
  }

 private:
  static std::uint32_t key(Slot s) { return std::uint32_t{s.level} << 16 | s.field; }
  void name_slot(Slot s) { names_.emplace(key(s), Name{fmt::format("?c{}_{}", s.level + 1, s.field + 1), true}); }
  void name_slots(ExprId id) {
    const Expr& e = rs_.expr(id);
    if (e.op == ExprOp::Slot) name_slot(e.slot);
    if (operand_count(e.op) >= 1) name_slots(e.lhs);
    if (operand_count(e.op) == 2) name_slots(e.rhs);
  }

  // A slot as its variable's name, or (`bound`, and its level is matched) its value.
  [[nodiscard]] std::string slot_text(Slot s, std::size_t below) const {
    if (s.level < below && facts_[s.level].valid()) return wm_.fields(facts_[s.level])[s.field].to_string(rs_.symbols);
    auto it = names_.find(key(s));
    return it != names_.end() ? it->second.text : "?_";
  }
  [[nodiscard]] std::string expr_text(ExprId id, std::size_t below) const {
    const Expr& e = rs_.expr(id);
    switch (e.op) {
      case ExprOp::Const: return e.value.to_string(rs_.symbols);
      case ExprOp::Slot: return slot_text(e.slot, below);
      case ExprOp::Neg: return "-" + expr_text(e.lhs, below);
      default: break;
    }
    auto op = kOpText[static_cast<std::size_t>(e.op)];
    if (is_function(e.op))
      return fmt::format("{}({}{})", op, expr_text(e.lhs, below), operand_count(e.op) == 2 ? ", " + expr_text(e.rhs, below) : "");
    auto side = [&](ExprId x) {
      std::string t = expr_text(x, below);
      const Expr& s = rs_.expr(x);
      bool bare = s.op == ExprOp::Const || s.op == ExprOp::Slot || is_function(s.op) || s.op == ExprOp::Neg;
      return bare ? t : "(" + t + ")";
    };
    return fmt::format("{} {} {}", side(e.lhs), op, side(e.rhs));
  }

  // Condition `l` as written: its pattern, then its tests. `bound`: with the values of the
  // levels before it put in.
  [[nodiscard]] std::string condition_text(std::size_t l, bool bound) const {
    const BetaNode& n = rs_.node(chain_[l]);
    const AlphaNode& a = rs_.alpha(n.alpha);
    std::size_t below = bound ? l : 0;
    std::vector<std::string> fields(a.arity);
    for (std::uint16_t f = 0; f < a.arity; ++f) fields[f] = slot_text({static_cast<std::uint16_t>(l), f}, 0);
    for (const SameTest& t : a.sames) fields[t.b] = fields[t.a];
    for (const JoinTest& t : n.tests) fields[t.right_field] = slot_text(t.left, below);
    for (const ConstTest& t : a.consts) fields[t.field] = t.value.to_string(rs_.symbols);
    std::string out = n.kind == NodeKind::Negative ? "not (" : "(";
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? " " : "") + fields[i];
    out += ")";
    for (ExprId f : n.filters) out += " " + expr_text(f, below);
    return out;
  }

  // The pattern's name (its first field's constant), or "such".
  [[nodiscard]] std::string head(const AlphaNode& a) const {
    for (const ConstTest& t : a.consts)
      if (t.field == 0) return t.value.to_string(rs_.symbols);
    return "such";
  }
  // Whether some fact has the pattern's arity and name (its other constants aside).
  [[nodiscard]] bool named(const AlphaNode& a) const {
    const ConstTest* name = nullptr;
    for (const ConstTest& t : a.consts)
      if (t.field == 0) name = &t;
    for (std::size_t id = 0; id < wm_.id_bound(); ++id) {
      FactId f = FactId::from_index(id);
      if (!wm_.alive(f) || wm_.fields(f).size() != a.arity) continue;
      if (!name || wm_.fields(f)[0] == name->value) return true;
    }
    return false;
  }

  enum class Fails { None, Shape, Same, Join, Filter };
  // Whether fact `f` joins the match at level `l`; the first test it fails, and which.
  Fails accepts(std::size_t l, FactId f, std::size_t& which) {
    ++steps_;
    const BetaNode& n = rs_.node(chain_[l]);
    const AlphaNode& a = rs_.alpha(n.alpha);
    std::span<const Value> fields = wm_.fields(f);
    if (fields.size() != a.arity) return Fails::Shape;
    for (const ConstTest& t : a.consts)
      if (!(fields[t.field] == t.value)) return Fails::Shape;
    for (which = 0; which < a.sames.size(); ++which)
      if (!(fields[a.sames[which].a] == fields[a.sames[which].b])) return Fails::Same;
    for (which = 0; which < n.tests.size(); ++which) {
      const JoinTest& t = n.tests[which];
      if (!(wm_.fields(facts_[t.left.level])[t.left.field] == fields[t.right_field])) return Fails::Join;
    }
    facts_[l] = f;
    auto at = [&](std::uint16_t lv) { return facts_[lv]; };
    for (which = 0; which < n.filters.size(); ++which)
      if (!holds(rs_.exprs, wm_, n.filters[which], at)) return Fails::Filter;
    return Fails::None;
  }

  void reached(std::size_t level) {
    if (level <= best_) return;  // level 0: nothing matched, best_facts_ stays empty
    best_ = level;
    best_facts_.assign(facts_.begin(), facts_.begin() + static_cast<std::ptrdiff_t>(level));
  }

  void step(std::size_t l, Explanation& e) {
    reached(l);
    if (steps_ > limits_.max_steps) return;
    if (l == chain_.size()) {
      ++e.matches;
      return;
    }
    std::size_t which = 0;
    if (rs_.node(chain_[l]).kind == NodeKind::Negative) {
      for (std::size_t id = 0; id < wm_.id_bound(); ++id)
        if (wm_.alive(FactId::from_index(id)) && accepts(l, FactId::from_index(id), which) == Fails::None) return;
      facts_[l] = FactId();
      step(l + 1, e);
      return;
    }
    for (std::size_t id = 0; id < wm_.id_bound() && steps_ <= limits_.max_steps; ++id)
      if (wm_.alive(FactId::from_index(id)) && accepts(l, FactId::from_index(id), which) == Fails::None) step(l + 1, e);
  }

  // Condition `l` fails on the partial match in facts_: say why.
  void blame(std::size_t l, Explanation& e) {
    const BetaNode& n = rs_.node(chain_[l]);
    const AlphaNode& a = rs_.alpha(n.alpha);
    e.failing = condition_text(l, true);
    bool negative = n.kind == NodeKind::Negative;
    std::size_t of_state = 0;
    for (std::size_t id = 0; id < wm_.id_bound(); ++id) {
      FactId f = FactId::from_index(id);
      if (!wm_.alive(f)) continue;
      std::size_t which = 0;
      Fails why = accepts(l, f, which);
      if (why == Fails::Shape) continue;
      ++of_state;
      if (negative != (why == Fails::None)) continue;
      ++e.closest_total;
      if (e.closest.size() >= limits_.max_closest) continue;
      std::string text;
      std::span<const Value> fields = wm_.fields(f);
      if (why == Fails::Same) {
        const SameTest& t = a.sames[which];
        text = fmt::format("fields {} and {} differ ({} and {})", t.a + 1, t.b + 1, fields[t.a].to_string(rs_.symbols),
                            fields[t.b].to_string(rs_.symbols));
      } else if (why == Fails::Join) {
        const JoinTest& t = n.tests[which];
        text = fmt::format("{} is {} here, not {}", slot_text(t.left, 0), fields[t.right_field].to_string(rs_.symbols),
                            slot_text(t.left, l));
      } else if (why == Fails::Filter) {
        facts_[l] = f;
        text = fmt::format("{} is false ({})", expr_text(n.filters[which], 0), expr_text(n.filters[which], l + 1));
      }
      e.closest.push_back({std::vector<Value>(fields.begin(), fields.end()), std::move(text)});
    }
    if (!negative) {
      // What is on its way: a delayed fact with the pattern's constants that joins the match.
      for (const auto& [at, fields] : pending_) {
        if (fields.size() != a.arity || e.coming.size() >= limits_.max_closest) continue;
        bool ok = true;
        for (const ConstTest& t : a.consts) ok = ok && fields[t.field] == t.value;
        for (const SameTest& t : a.sames) ok = ok && fields[t.a] == fields[t.b];
        for (const JoinTest& t : n.tests) ok = ok && wm_.fields(facts_[t.left.level])[t.left.field] == fields[t.right_field];
        if (ok) e.coming.push_back({fields, at});
      }
    }
    if (negative) e.why = fmt::format("the `not` sees {} fact{}", e.closest_total, e.closest_total == 1 ? "" : "s");
    else if (of_state == 0) e.why = named(a) ? "no fact has this pattern's constants" : fmt::format("there is no {} fact", head(a));
    else e.why = fmt::format("{} fact{} with this pattern's name and constants, none meeting its joins and tests", of_state,
                             of_state == 1 ? "" : "s");
  }

  const CompiledRules& rs_;
  const WorkingMemory& wm_;
  const PendingList& pending_;
  const ExplainLimits& limits_;
  std::vector<NodeId> chain_;
  struct Name {
    std::string text;
    bool generated;  // the goal's: named by condition and field (?c2_3)
  };
  std::map<std::uint32_t, Name> names_;  // by key(slot): where each variable is bound
  std::vector<FactId> facts_;
  std::size_t steps_ = 0;
  std::size_t best_ = 0;
  std::vector<FactId> best_facts_;
};

}  // namespace

std::vector<Explanation> explain_rules(const CompiledRules& rs, const WorkingMemory& wm, const PendingList& pending,
                                       const ExplainLimits& limits) {
  std::vector<Explanation> out;
  for (const Rule& r : rs.rules) {
    Explanation e;
    e.name = r.name;
    e.unconditional = r.unconditional;
    if (!r.terminal.valid()) {  // a rule the checker proved can never match
      e.why = "its conditions can never hold together (see fasc check)";
      out.push_back(std::move(e));
      continue;
    }
    out.push_back(Explainer(rs, wm, pending, limits, r.terminal, &r.vars).run(std::move(e)));
  }
  return out;
}

std::vector<Explanation> explain_goal(const CompiledRules& rs, const WorkingMemory& wm, const PendingList& pending,
                                      const ExplainLimits& limits) {
  if (!rs.goal) return {};
  Explanation e;
  e.name = "goal";
  e.is_goal = true;
  std::vector<Explanation> out;
  out.push_back(Explainer(rs, wm, pending, limits, *rs.goal, nullptr).run(std::move(e)));
  return out;
}

}  // namespace fas
