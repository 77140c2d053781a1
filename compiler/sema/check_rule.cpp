// Rules and the goal: bindings, patterns against the states, deletes against what was matched.
#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "ast/ast_dump.h"
#include "fas/time.h"
#include "sema/checker.h"

namespace fas::sema {

namespace {

std::string_view section_name(ast::SectionKind k) {
  switch (k) {
    case ast::SectionKind::Pre: return "pre";
    case ast::SectionKind::Delete: return "delete";
    case ast::SectionKind::Add: return "add";
    case ast::SectionKind::Action: return "action";
    case ast::SectionKind::Delay: return "delay";
    case ast::SectionKind::Priority: return "priority";
    case ast::SectionKind::Unconditional: return "unconditional";
  }
  return "";
}

bool numeric(Type t) { return t == Type::Any || t == Type::Int || t == Type::Num; }

bool same_terms(const std::vector<Term>& a, const std::vector<Term>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].kind != b[i].kind) return false;
    if (a[i].kind == Term::Kind::Const && !(a[i].value == b[i].value)) return false;
    if (a[i].kind == Term::Kind::Var && a[i].var != b[i].var) return false;
    if (a[i].kind == Term::Kind::Wildcard) return false;
  }
  return true;
}

VarId new_var(Body& body, std::string name, Loc loc, bool is_fact, bool local) {
  body.vars.push_back(Variable{std::move(name), Type::Any, loc, is_fact, local});
  return VarId::from_index(body.vars.size() - 1);
}

}  // namespace

void Checker::refine_types(Pattern& p, const std::vector<ShapeId>& admitting, Scope& scope) {
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    if (p.terms[i].kind != Term::Kind::Var) continue;
    std::optional<Type> common;
    for (ShapeId id : admitting) {
      const Slot& sl = out_.shapes[id.index()].slots[i];
      Type t = sl.is_const ? type_of(sl.constant) : sl.type;
      if (!common) common = t;
      else if (*common != t) common = Type::Any;
    }
    Variable& v = scope.body->vars[p.terms[i].var.index()];
    if (common) v.type = join(v.type, *common).value_or(v.type);
  }
}

std::optional<Pattern> Checker::check_pattern(const ast::Tuple& t, Scope& scope, bool negated) {
  if (t.fields.empty()) {
    diags_.report(DiagKind::EmptyTuple, t.loc, "a pattern has at least one field");
    return std::nullopt;
  }
  Pattern p;
  p.loc = t.loc;
  p.negated = negated;
  std::vector<FieldInfo> infos;
  bool ok = true;
  for (ast::ExprId id : t.fields) {
    const ast::Expr& e = file_->expr(id);
    Term term;
    FieldInfo info;
    info.loc = e.loc;
    if (e.kind == ast::ExprKind::Var) {
      std::optional<VarId> v = scope.find(e.name());
      if (v && scope.body->vars[v->index()].is_fact) {
        diags_.report(DiagKind::FactVariableMisuse, e.loc,
                      fmt::format("?{} already names a matched fact; use another name for a field", e.name()));
        ok = false;
        continue;
      }
      if (!v) {
        v = new_var(*scope.body, e.name(), e.loc, false, negated);
        (negated ? *scope.local : scope.names)[e.name()] = *v;
      }
      term = Term::variable(*v);
      info.type = scope.body->vars[v->index()].type;
    } else if (e.kind == ast::ExprKind::Wildcard) {
      term.kind = Term::Kind::Wildcard;
    } else if (e.kind == ast::ExprKind::Literal ||
               (e.kind == ast::ExprKind::Neg && file_->expr(e.lhs).kind == ast::ExprKind::Literal)) {
      auto v = constant(id, Use::Test);
      if (!v) { ok = false; continue; }
      term = Term::constant(*v);
      info = FieldInfo::constant(*v, e.loc);
    } else {
      diags_.report(DiagKind::ExpressionInPattern, e.loc,
                    "a pattern field is a constant, a variable or ?_; bind a variable here and "
                    "compare it in a test (`?x == ...`)");
      ok = false;
      continue;
    }
    p.terms.push_back(term);
    infos.push_back(info);
  }
  if (!ok) return std::nullopt;
  auto admitting = index_->admit(infos, t.loc, [&] { return tuple_text(t); }, diags_);
  if (admitting.empty()) return std::nullopt;
  p.shape = admitting[0];
  refine_types(p, admitting, scope);
  return p;
}

void Checker::check_conditions(const std::vector<ast::Condition>& conds, Scope& scope) {
  // Positive patterns bind, wherever they stand; then `not`s and tests see all those bindings.
  std::vector<std::pair<std::size_t, Pattern>> found;
  for (std::size_t i = 0; i < conds.size(); ++i) {
    const ast::Condition& c = conds[i];
    if (c.kind != ast::CondKind::Pattern) continue;
    VarId fact;
    if (!c.fact_var.empty()) {
      if (scope.find(c.fact_var)) {
        diags_.report(DiagKind::FactVariableMisuse, c.fact_var_loc,
                      fmt::format("?{} is already bound; a fact variable needs a name of its own", c.fact_var));
      } else {
        fact = new_var(*scope.body, c.fact_var, c.fact_var_loc, true, false);
        scope.names[c.fact_var] = fact;
      }
    }
    if (auto p = check_pattern(c.tuple, scope, false)) {
      p->fact_var = fact;
      found.emplace_back(i, std::move(*p));
    }
  }
  for (std::size_t i = 0; i < conds.size(); ++i) {
    if (conds[i].kind != ast::CondKind::Not) continue;
    std::map<std::string, VarId> local;
    scope.local = &local;
    if (auto p = check_pattern(conds[i].tuple, scope, true)) {
      for (const ast::Condition& t : conds[i].tests)
        if (auto test = check_test(t, scope)) p->tests.push_back(*test);
      found.emplace_back(i, std::move(*p));
    }
    scope.local = nullptr;
  }
  std::stable_sort(found.begin(), found.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (auto& [i, p] : found) scope.body->patterns.push_back(std::move(p));

  for (const ast::Condition& c : conds)
    if (c.kind == ast::CondKind::Test)
      if (auto t = check_test(c, scope)) scope.body->tests.push_back(*t);
}

std::optional<Test> Checker::check_test(const ast::Condition& c, Scope& scope) {
  auto lhs = check_expr(c.lhs, &scope, Use::Test);
  auto rhs = check_expr(c.rhs, &scope, Use::Test);
  if (!lhs || !rhs) return std::nullopt;
  bool ordered = c.op != ast::CmpOp::Eq && c.op != ast::CmpOp::Ne;
  if (ordered && (!numeric(out_.expr(*lhs).type) || !numeric(out_.expr(*rhs).type))) {
    Type bad = numeric(out_.expr(*lhs).type) ? out_.expr(*rhs).type : out_.expr(*lhs).type;
    diags_.report(DiagKind::TypeMismatch, c.loc,
                  fmt::format("this comparison orders numbers, not values of type {} (== and != "
                              "compare anything)", type_name(bad)));
    return std::nullopt;
  }
  return Test{c.loc, c.op, *lhs, *rhs};
}

std::optional<std::uint32_t> Checker::check_delete(const ast::DeleteItem& d, Scope& scope) {
  const auto& patterns = scope.body->patterns;
  if (d.is_fact_var) {
    auto v = scope.find(d.fact_var);
    if (!v) {
      diags_.report(DiagKind::UnboundVariable, d.loc,
                    fmt::format("?{} is not bound; bind a matched fact with `?{} <- (pattern)` in pre",
                                d.fact_var, d.fact_var));
      return std::nullopt;
    }
    if (!scope.body->vars[v->index()].is_fact) {
      diags_.report(DiagKind::FactVariableMisuse, d.loc,
                    fmt::format("?{} holds a field's value, not a fact: delete a pattern, or bind the "
                                "fact with `?f <- (pattern)`", d.fact_var));
      return std::nullopt;
    }
    for (std::size_t i = 0; i < patterns.size(); ++i)
      if (patterns[i].fact_var == *v) return static_cast<std::uint32_t>(i);
    return std::nullopt;  // its pattern had an error of its own
  }

  std::vector<Term> terms;
  bool ok = true;
  for (ast::ExprId id : d.tuple.fields) {
    const ast::Expr& e = file_->expr(id);
    Term term;
    if (e.kind == ast::ExprKind::Var) {
      auto it = scope.names.find(e.name());
      if (it == scope.names.end()) {
        diags_.report(DiagKind::UnboundVariable, e.loc,
                      fmt::format("?{} is not bound by any precondition (a `not` pattern binds nothing)", e.name()));
        ok = false;
        continue;
      }
      term = Term::variable(it->second);
    } else if (e.kind == ast::ExprKind::Wildcard) {
      diags_.report(DiagKind::MisplacedWildcard, e.loc,
                    "a delete names one matched fact, so ?_ cannot stand in it; bind the fact with "
                    "`?f <- (pattern)` and delete ?f");
      ok = false;
      continue;
    } else if (auto v = e.kind == ast::ExprKind::Literal || e.kind == ast::ExprKind::Neg
                            ? constant(id, Use::Test) : std::nullopt) {
      term = Term::constant(*v);
    } else {
      diags_.report(DiagKind::ExpressionInPattern, e.loc,
                    "a delete repeats a precondition pattern: constants and variables only");
      ok = false;
      continue;
    }
    terms.push_back(term);
  }
  if (!ok) return std::nullopt;
  for (std::size_t i = 0; i < patterns.size(); ++i)
    if (!patterns[i].negated && !patterns[i].from_delay && same_terms(patterns[i].terms, terms))
      return static_cast<std::uint32_t>(i);
  diags_.report(DiagKind::DeleteUnmatched, d.loc,
                fmt::format("{} is not one of the facts this rule's preconditions match; a rule "
                            "deletes only what it matched", tuple_text(d.tuple)));
  return std::nullopt;
}

std::optional<Tuple> Checker::check_tuple(const ast::Tuple& t, Scope& scope, Use use) {
  if (t.fields.empty()) {
    diags_.report(DiagKind::EmptyTuple, t.loc,
                  use == Use::Action ? "an action has at least one field (its command)"
                                     : "a fact has at least one field");
    return std::nullopt;
  }
  Tuple out;
  out.loc = t.loc;
  std::vector<FieldInfo> infos;
  bool ok = true;
  for (ast::ExprId id : t.fields) {
    auto x = check_expr(id, &scope, use);
    if (!x) { ok = false; continue; }
    out.fields.push_back(*x);
    const Expr& e = out_.expr(*x);
    infos.push_back(FieldInfo{e.op == ExprOp::Const, e.value, e.type, file_->expr(id).loc});
  }
  if (!ok) return std::nullopt;
  if (use == Use::Add) {
    auto admitting = index_->admit(infos, t.loc, [&] { return tuple_text(t); }, diags_);
    if (admitting.empty()) return std::nullopt;
    out.shape = admitting[0];
  }
  return out;
}

void Checker::check_delay(const ast::DelaySpec& spec, Scope& scope, Rule& rule) {
  using K = ast::DelaySpec::Kind;
  if (spec.kind == K::None) return;
  if (spec.kind == K::Lookup) {
    // `(Time Robot ?r op1)` is the fact (Time Robot ?r op1 ?d) with its duration ?d: a
    // precondition of its own, matched with the others.
    Pattern p;
    p.loc = spec.lookup.loc;
    p.from_delay = true;
    std::vector<FieldInfo> infos;
    Value head = Value::symbol(out_.symbols.intern(spec.lookup_head));
    p.terms.push_back(Term::constant(head));
    infos.push_back(FieldInfo::constant(head, spec.lookup.loc));
    bool ok = true;
    for (ast::ExprId id : spec.lookup.fields) {
      const ast::Expr& e = file_->expr(id);
      Term term;
      FieldInfo info;
      info.loc = e.loc;
      if (e.kind == ast::ExprKind::Var) {
        auto it = scope.names.find(e.name());
        if (it == scope.names.end() || scope.body->vars[it->second.index()].is_fact) {
          diags_.report(DiagKind::UnboundVariable, e.loc,
                        fmt::format("?{} is not bound by any precondition; a delay lookup uses bound "
                                    "variables only", e.name()));
          ok = false;
          continue;
        }
        term = Term::variable(it->second);
        info.type = scope.body->vars[it->second.index()].type;
      } else if (auto v = constant(id, Use::Delay)) {
        term = Term::constant(*v);
        info = FieldInfo::constant(*v, e.loc);
      } else {
        ok = false;
        continue;
      }
      p.terms.push_back(term);
      infos.push_back(info);
    }
    if (!ok) return;
    VarId d = new_var(*scope.body, "$delay", spec.lookup.loc, false, false);
    p.terms.push_back(Term::variable(d));
    infos.push_back(FieldInfo::typed(Type::Num, spec.lookup.loc));
    std::string text = "(" + spec.lookup_head;
    for (ast::ExprId id : spec.lookup.fields) text += " " + ast::expr_text(*file_, id);
    text += " <duration>)";
    auto admitting = index_->admit(infos, spec.lookup.loc, [&] { return text; }, diags_);
    if (admitting.empty()) return;
    p.shape = admitting[0];
    refine_types(p, admitting, scope);
    Type dt = scope.body->vars[d.index()].type;
    scope.body->vars[d.index()].type = dt == Type::Any ? Type::Num : dt;
    scope.body->patterns.push_back(std::move(p));
    rule.delay.kind = Delay::Kind::Expr;
    rule.delay.expr = add_expr(Expr{ExprOp::Var, Type::Num, Value::integer(0), d, {}, {}});
    rule.delay.fixed = Distribution::constant(1);
    return;
  }

  const ast::Expr& e = file_->expr(spec.value);
  // `?time * triangular(0.8, 1, 1.4)`: a computed duration scaled by a distribution (the search
  // plans on the scale's mean, or its plan value; the simulator samples it).
  auto is_dist = [&](ast::ExprId id) {
    const ast::Expr& c = file_->expr(id);
    return c.kind == ast::ExprKind::Call && find_distribution(c.name()).has_value();
  };
  if (e.kind == ast::ExprKind::Binary && e.op == ast::BinOp::Mul && is_dist(e.lhs) != is_dist(e.rhs)) {
    ast::ExprId call = is_dist(e.lhs) ? e.lhs : e.rhs, other = is_dist(e.lhs) ? e.rhs : e.lhs;
    auto dist = check_distribution(file_->expr(call));
    auto x = check_expr(other, &scope, Use::Delay);
    if (!dist || !x) return;
    if (!numeric(out_.expr(*x).type)) {
      diags_.report(DiagKind::TypeMismatch, file_->expr(other).loc,
                    fmt::format("a delay is a number of time units, not a value of type {}", type_name(out_.expr(*x).type)));
      return;
    }
    rule.delay.kind = Delay::Kind::Expr;
    rule.delay.expr = *x;
    rule.delay.fixed = *dist;
  } else if (e.kind == ast::ExprKind::Call) {
    auto dist = check_distribution(e);
    if (!dist) return;
    rule.delay.fixed = *dist;
  } else {
    auto x = check_expr(spec.value, &scope, Use::Delay);
    if (!x) return;
    const Expr& v = out_.expr(*x);
    if (!numeric(v.type)) {
      diags_.report(DiagKind::TypeMismatch, e.loc,
                    fmt::format("a delay is a number of time units, not a value of type {}", type_name(v.type)));
      return;
    }
    if (v.op == ExprOp::Const) {
      if (v.value.as_number() < 0) {
        diags_.report(DiagKind::NegativeDelay, e.loc,
                      fmt::format("delay {} is negative: a rule cannot end before it starts",
                                  v.value.to_string(out_.symbols)));
        return;
      }
      rule.delay.fixed = Distribution::constant(v.value.as_number());
    } else {
      rule.delay.kind = Delay::Kind::Expr;
      rule.delay.expr = *x;
      rule.delay.fixed = Distribution::constant(1);
    }
  }
  if (spec.plan) {
    auto p = constant(*spec.plan, Use::Param);
    if (!p) return;
    if (!p->is_number() || p->as_number() < 0) {
      diags_.report(DiagKind::NegativeDelay, file_->expr(*spec.plan).loc,
                    "a plan value is a non-negative number of time units");
      return;
    }
    rule.delay.plan = p->as_number();
  }
}

void Checker::check_period(const ast::DelaySpec& spec, Rule& rule) {
  if (spec.kind == ast::DelaySpec::Kind::Lookup) {
    diags_.report(DiagKind::InvalidPeriod, spec.loc,
                  "the period of an unconditional rule is a number or a distribution, not a lookup");
    return;
  }
  const ast::Expr& e = file_->expr(spec.value);
  std::optional<Distribution> d;
  if (e.kind == ast::ExprKind::Call) {
    d = check_distribution(e);
    if (!d) return;
  } else {
    auto v = constant(spec.value, Use::Period);
    if (!v) return;
    if (!v->is_number()) {
      diags_.report(DiagKind::InvalidPeriod, e.loc, "the period of an unconditional rule is a number");
      return;
    }
    d = Distribution::constant(v->as_number());
  }
  if (d->mean() <= 0) {
    diags_.report(DiagKind::InvalidPeriod, spec.loc,
                  "the period of an unconditional rule must be positive (it fires every period)");
    return;
  }
  rule.unconditional = true;
  rule.period = *d;
  if (spec.plan) {
    auto p = constant(*spec.plan, Use::Param);
    if (p && p->is_number() && p->as_number() > 0) rule.period_plan = p->as_number();
    else if (p) diags_.report(DiagKind::InvalidPeriod, file_->expr(*spec.plan).loc, "a plan period is a positive number");
  }
  // The period used is a time the engine keeps exactly (fas/time.h): one tick at least.
  double used = rule.period_plan ? *rule.period_plan : rule.period.mean();
  if (auto t = Time::from_units(used); !t || *t < Time::ticks(1))
    diags_.report(DiagKind::InvalidPeriod, spec.loc,
                  fmt::format("a period of {} time units is not a time from one tick (1e-9) to {}", used,
                              Time::ticks(Time::kMaxTicks).text()));
}

void Checker::check_rule(const ast::FasFile& f, const ast::Rule& r) {
  file_ = &f;
  Rule rule;
  rule.name = r.name;
  rule.loc = r.loc;

  std::array<std::optional<Loc>, 7> seen;
  for (const ast::SectionRef& s : r.sections) {
    auto& first = seen[static_cast<std::size_t>(s.kind)];
    if (first) {
      Diagnostic& d = diags_.report(DiagKind::DuplicateSection, s.loc,
          fmt::format("rule '{}' has a second `{}` section (write it once, with all its items)",
                      r.name, section_name(s.kind)));
      d.notes.push_back({*first, "the first is here"});
    } else {
      first = s.loc;
    }
  }

  Scope scope;
  scope.body = &rule.body;
  check_conditions(r.pre, scope);
  check_delay(r.delay, scope, rule);
  warn_scaled_delay(r, rule);
  // A fixed delay and a period are times the engine keeps exactly (fas/time.h): they must round
  // to one (and a period to one tick at least), or the run could not use them.
  if (r.delay.kind != ast::DelaySpec::Kind::None && rule.delay.kind == Delay::Kind::Fixed) {
    double planned = rule.delay.plan ? *rule.delay.plan : rule.delay.fixed.mean();
    if (!Time::from_units(planned))
      diags_.report(DiagKind::NumberOutOfRange, r.delay.loc,
                    fmt::format("a delay of {} time units is beyond the largest time, {}", planned,
                                Time::ticks(Time::kMaxTicks).text()));
  }
  for (const ast::DeleteItem& d : r.deletes)
    if (auto i = check_delete(d, scope))
      if (std::find(rule.deletes.begin(), rule.deletes.end(), *i) == rule.deletes.end())
        rule.deletes.push_back(*i);
  for (const ast::Tuple& t : r.adds)
    if (auto x = check_tuple(t, scope, Use::Add)) rule.adds.push_back(std::move(*x));
  for (const ast::Tuple& t : r.actions)
    if (auto x = check_tuple(t, scope, Use::Action)) rule.actions.push_back(std::move(*x));

  if (r.priority) {
    if (*r.priority < 1 || *r.priority > out_.priority_levels)
      diags_.report(DiagKind::PriorityOutOfRange, r.priority_loc,
                    fmt::format("priority {} is outside 1..{} (declare more levels with `priorities N`)",
                                *r.priority, out_.priority_levels));
    else
      rule.priority = *r.priority;
  }
  if (r.unconditional) check_period(r.period, rule);
  if (r.pre.empty() && !r.unconditional)
    diags_.report(DiagKind::EmptyPrecondition, r.loc,
                  fmt::format("rule '{}' has no precondition, so it would fire forever; give it a "
                              "`pre` or make it `unconditional every T`", r.name));
  out_.rules.push_back(std::move(rule));
}

void Checker::check_goal(const ast::FasFile& f, const ast::Goal& g) {
  file_ = &f;
  Goal goal;
  goal.loc = g.loc;
  if (g.conditions.empty()) {
    diags_.report(DiagKind::EmptyPrecondition, g.loc, "a goal has at least one condition");
    return;
  }
  Scope scope;
  scope.body = &goal.body;
  check_conditions(g.conditions, scope);
  out_.goal = std::move(goal);
}

}  // namespace fas::sema
