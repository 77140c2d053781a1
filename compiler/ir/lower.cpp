#include "ir/lower.h"

#include <algorithm>
#include <map>

#include "match/eval.h"

namespace fas::ir {

namespace {

class Lowering {
 public:
  Lowering(const sema::Program& in, Program& out, JoinOrder join_order) : in_(in), out_(out) {
    if (join_order == JoinOrder::Optimised) stats_.emplace(in);
  }

  Rule rule(const sema::Rule& r) {
    Rule out = body(r.name, r.body);
    fas::Rule& info = out.info;
    info.name = r.name;
    info.priority = r.priority;
    for (std::uint32_t p : r.deletes) info.deletes.push_back(out.info.pattern_level[p]);
    for (const sema::Tuple& t : r.adds) info.adds.push_back(templ(t));
    for (const sema::Tuple& t : r.actions) info.actions.push_back(templ(t));
    info.delay.kind = r.delay.kind == sema::Delay::Kind::Expr ? Delay::Kind::Expr : Delay::Kind::Fixed;
    info.delay.fixed = r.delay.fixed;
    info.delay.plan = r.delay.plan;
    if (r.delay.kind == sema::Delay::Kind::Expr) info.delay.expr = expr(r.delay.expr);
    info.unconditional = r.unconditional;
    info.period = r.period;
    info.period_plan = r.period_plan;
    return out;
  }

  Rule goal(const sema::Goal& g) {
    Rule out = body("goal", g.body);
    out.is_goal = true;
    return out;
  }

 private:
  Rule body(const std::string& name, const sema::Body& b) {
    slots_.assign(b.vars.size(), std::nullopt);
    Rule out;
    out.name = name;
    // Network order: the positive patterns (they bind) as written or as the join order chooses
    // (ir/join_order.h), then the `not`s.
    std::vector<std::size_t> order;
    if (stats_) order = stats_->order(b);
    else
      for (std::size_t i = 0; i < b.patterns.size(); ++i)
        if (!b.patterns[i].negated) order.push_back(i);
    for (std::size_t i = 0; i < b.patterns.size(); ++i)
      if (b.patterns[i].negated) order.push_back(i);
    out.info.pattern_level.resize(b.patterns.size());
    out.info.levels = static_cast<std::uint16_t>(order.size());
    for (std::size_t level = 0; level < order.size(); ++level) {
      const sema::Pattern& p = b.patterns[order[level]];
      out.info.pattern_level[order[level]] = static_cast<std::uint16_t>(level);
      out.info.negated_level.push_back(p.negated);
      std::map<std::uint32_t, std::uint16_t> locals;
      out.conditions.push_back(condition(p, static_cast<std::uint16_t>(level), locals));
      // A `not { ... }`'s tests read its own fact (its local variables) and the outer slots.
      for (auto [var, field] : locals) slots_[var] = Slot{static_cast<std::uint16_t>(level), field};
      for (const sema::Test& t : p.tests) out.conditions.back().filters.push_back(test(t));
      for (auto [var, field] : locals) slots_[var].reset();
    }
    for (std::size_t v = 0; v < b.vars.size(); ++v)
      if (slots_[v] && !b.vars[v].is_fact && !b.vars[v].local)
        out.info.vars.push_back(VarInfo{b.vars[v].name, *slots_[v]});
    for (const sema::Test& t : b.tests) {
      ExprId filter = test(t);
      int level = deepest(filter);
      if (level < 0) {
        // No variables: decided now, once.
        WorkingMemory none;
        auto at = [](std::uint16_t) { return FactId(); };
        if (!holds(out_.exprs, none, filter, at)) out.never = true;
        continue;
      }
      out.conditions[static_cast<std::size_t>(level)].filters.push_back(filter);
    }
    return out;
  }

  // `local` gets a `not`'s own variables, each with the field where it first stands.
  Condition condition(const sema::Pattern& p, std::uint16_t level, std::map<std::uint32_t, std::uint16_t>& local) {
    Condition c;
    c.negated = p.negated;
    c.arity = static_cast<std::uint16_t>(p.terms.size());
    for (std::uint16_t i = 0; i < p.terms.size(); ++i) {
      const sema::Term& t = p.terms[i];
      if (t.kind == sema::Term::Kind::Const) {
        c.consts.push_back(ConstTest{i, t.value});
      } else if (t.kind == sema::Term::Kind::Var) {
        auto& slot = slots_[t.var.index()];
        if (slot) {
          if (slot->level == level) c.sames.push_back(SameTest{slot->field, i});
          else c.joins.push_back(JoinTest{*slot, i});
        } else if (p.negated) {
          auto [it, fresh] = local.emplace(t.var.value, i);
          if (!fresh) c.sames.push_back(SameTest{it->second, i});
        } else {
          slot = Slot{level, i};
        }
      }
    }
    std::sort(c.consts.begin(), c.consts.end(), [](auto& a, auto& b) { return a.field < b.field; });
    return c;
  }

  ExprId test(const sema::Test& t) {
    ExprOp op = static_cast<ExprOp>(static_cast<int>(ExprOp::Eq) + static_cast<int>(t.op));
    ExprId lhs = expr(t.lhs), rhs = expr(t.rhs);
    out_.exprs.push_back(Expr{op, Value::integer(0), {}, lhs, rhs});
    return ExprId::from_index(out_.exprs.size() - 1);
  }

  // The deepest level an expression reads, or -1 for a constant one.
  int deepest(ExprId id) const {
    const Expr& e = out_.exprs[id.index()];
    if (e.op == ExprOp::Const) return -1;
    if (e.op == ExprOp::Slot) return e.slot.level;
    return std::max(deepest(e.lhs), operand_count(e.op) == 2 ? deepest(e.rhs) : -1);
  }

  ExprId expr(sema::ExprId id) {
    const sema::Expr& e = in_.expr(id);
    Expr x;
    switch (e.op) {
      case sema::ExprOp::Const: x.op = ExprOp::Const; x.value = e.value; break;
      case sema::ExprOp::Var: x.op = ExprOp::Slot; x.slot = *slots_[e.var.index()]; break;
      case sema::ExprOp::Neg: x.op = ExprOp::Neg; x.lhs = expr(e.lhs); break;
      case sema::ExprOp::Add: x.op = ExprOp::Add; break;
      case sema::ExprOp::Sub: x.op = ExprOp::Sub; break;
      case sema::ExprOp::Mul: x.op = ExprOp::Mul; break;
      case sema::ExprOp::Div: x.op = ExprOp::Div; break;
      case sema::ExprOp::Mod: x.op = ExprOp::Mod; break;
      case sema::ExprOp::Abs: x.op = ExprOp::Abs; break;
      case sema::ExprOp::Min: x.op = ExprOp::Min; break;
      case sema::ExprOp::Max: x.op = ExprOp::Max; break;
      case sema::ExprOp::Atan2: x.op = ExprOp::Atan2; break;
      case sema::ExprOp::Sqrt: x.op = ExprOp::Sqrt; break;
      case sema::ExprOp::Floor: x.op = ExprOp::Floor; break;
    }
    if (x.op != ExprOp::Neg && operand_count(x.op) >= 1) x.lhs = expr(e.lhs);
    if (operand_count(x.op) == 2) x.rhs = expr(e.rhs);
    out_.exprs.push_back(x);
    return ExprId::from_index(out_.exprs.size() - 1);
  }

  Template templ(const sema::Tuple& t) {
    Template out;
    for (sema::ExprId f : t.fields) out.fields.push_back(expr(f));
    return out;
  }

  const sema::Program& in_;
  Program& out_;
  std::optional<JoinStatistics> stats_;  // the join order's statistics, unless written order is kept
  std::vector<std::optional<Slot>> slots_;  // per variable of the body being lowered
};

}  // namespace

Program lower(const sema::Program& in, JoinOrder join_order) {
  Program out;
  out.symbols = in.symbols;
  out.priority_levels = in.priority_levels;
  out.graphs = in.graphs;
  for (const sema::Fact& f : in.init) out.init.push_back(f.fields);
  static_assert(static_cast<int>(sema::Type::Str) == static_cast<int>(SlotType::Str));
  for (const sema::Shape& shape : in.shapes) {
    State st;
    for (const sema::Slot& sl : shape.slots)
      st.slots.push_back(StateSlot{sl.is_const, sl.constant, static_cast<SlotType>(sl.type), sl.name});
    out.states.push_back(std::move(st));
  }
  if (in.heuristic.assembly) {
    const sema::HeuristicChoice& h = in.heuristic;
    Heuristic& r = out.heuristic;
    r.kind = Heuristic::Kind::Assembly;
    r.held.arity = static_cast<std::uint16_t>(h.held.terms.size());
    for (std::uint16_t i = 0; i < h.held.terms.size(); ++i) {
      const sema::Term& t = h.held.terms[i];
      if (t.kind == sema::Term::Kind::Const) r.held.consts.push_back(ConstTest{i, t.value});
      else if (t.kind != sema::Term::Kind::Var) continue;
      // A variable repeated in the pattern: its fields must be equal to its first.
      for (std::optional<std::uint16_t> named : {std::optional<std::uint16_t>(h.field), h.unit_field})
        if (named && i != *named && t.var == h.held.terms[*named].var) r.held.sames.push_back(SameTest{*named, i});
    }
    r.field = h.field;
    r.unit_field = h.unit_field;
    if (h.units) {
      AlphaNode& u = r.units.emplace();
      u.arity = static_cast<std::uint16_t>(h.units->terms.size());
      for (std::uint16_t i = 0; i < h.units->terms.size(); ++i)
        if (h.units->terms[i].kind == sema::Term::Kind::Const) u.consts.push_back(ConstTest{i, h.units->terms[i].value});
      r.units_unit = h.units_unit;
      r.units_graph = h.units_graph;
    }
    r.robots = h.robots;
    r.fetch = h.fetch;
    r.op_time = h.op_time;
  }
  Lowering l(in, out, join_order);
  for (const sema::Rule& r : in.rules) out.rules.push_back(l.rule(r));
  if (in.goal) out.goal = l.goal(*in.goal);
  return out;
}

}  // namespace fas::ir
