// Warnings about models the assembly estimate cannot see well (issue 16): legal rule sets whose
// search is orders of magnitude slower than it needs to be, or whose estimate assumes more than
// the rules give. They never change what is compiled.
#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "sema/checker.h"

namespace fas::sema {

namespace {
// Whether two patterns over the same state can match one fact: their constants agree wherever
// both have one (variables are taken as matching anything).
bool may_unify(const Pattern& a, const Pattern& b) {
  if (a.shape != b.shape || a.terms.size() != b.terms.size()) return false;
  for (std::size_t i = 0; i < a.terms.size(); ++i) {
    const Term &x = a.terms[i], &y = b.terms[i];
    if (x.kind == Term::Kind::Const && y.kind == Term::Kind::Const && !(x.value == y.value)) return false;
  }
  return true;
}

void collect_vars(const Program& p, ExprId id, std::vector<VarId>& out) {
  const Expr& e = p.expr(id);
  if (e.op == ExprOp::Var) out.push_back(e.var);
  if (e.lhs.valid()) collect_vars(p, e.lhs, out);
  if (e.rhs.valid()) collect_vars(p, e.rhs, out);
}
}  // namespace

// The held pattern a rule set over graphs most likely means: a fact a rule adds with, in one
// field, an assembly its graph patterns bound (`add (Avail ?made)` after `(Joins ?g ?op ?made ?a
// ?b)`), that field named ?assembly and the others ?_ (constants kept). Nothing when no rule
// adds one.
std::optional<std::string> Checker::suggested_held() const {
  // Where the graph facts name an assembly: (Joins G o parent a b), (Op G o kind parent w t),
  // (Child G o c), (Root G n), (Part G p), (Assembly G n k), (Contains G n p). The first two's
  // first field is the assembly the op makes.
  struct GraphFields {
    const char* head;
    std::size_t arity;
    std::vector<std::size_t> fields;
  };
  const GraphFields kAssemblyFields[] = {{"Joins", 6, {3, 4, 5}}, {"Op", 7, {4}},       {"Child", 4, {3}},
                                         {"Root", 3, {2}},        {"Part", 3, {2}},     {"Assembly", 4, {2}},
                                         {"Contains", 4, {2, 3}}};
  // First an assembly an op makes (Joins' and Op's parent), then any the graph patterns name.
  for (bool made_only : {true, false}) {
    for (const Rule& r : out_.rules) {
      std::vector<VarId> assemblies;
      for (const Pattern& p : r.body.patterns) {
        if (p.negated || p.terms.empty() || p.terms[0].kind != Term::Kind::Const) continue;
        for (std::size_t k = 0; k < std::size(kAssemblyFields); ++k) {
          SymbolId head = out_.symbols.find(kAssemblyFields[k].head);
          if (!head.valid() || !(p.terms[0].value == Value::symbol(head)) || p.terms.size() != kAssemblyFields[k].arity) continue;
          if (made_only && k > 1) continue;
          for (std::size_t f : kAssemblyFields[k].fields)
            if (p.terms[f].kind == Term::Kind::Var && (!made_only || f == kAssemblyFields[k].fields.front()))
              assemblies.push_back(p.terms[f].var);
        }
      }
      for (const Tuple& t : r.adds) {
        for (std::size_t f = 1; f < t.fields.size(); ++f) {
          const Expr& e = out_.expr(t.fields[f]);
          if (e.op != ExprOp::Var || std::find(assemblies.begin(), assemblies.end(), e.var) == assemblies.end()) continue;
          std::string text = "(";
          for (std::size_t i = 0; i < t.fields.size(); ++i) {
            const Expr& x = out_.expr(t.fields[i]);
            text += i ? " " : "";
            text += i == f ? "?assembly" : x.op == ExprOp::Const ? x.value.to_string(out_.symbols) : "?_";
          }
          return text + ")";
        }
      }
    }
  }
  return std::nullopt;
}

std::string Checker::pattern_text(const Pattern& p, const Body& body) const {
  std::string out = "(";
  for (std::size_t i = 0; i < p.terms.size(); ++i) {
    const Term& t = p.terms[i];
    out += i ? " " : "";
    if (t.kind == Term::Kind::Const) out += t.value.to_string(out_.symbols);
    else if (t.kind == Term::Kind::Var) out += "?" + body.vars[t.var.index()].name;
    else out += "?_";
  }
  return out + ")";
}

// The goal's product is made, but the held pattern never sees it: the estimate then counts the
// product's last op as still to do in every state, goal states included, and IDA* cannot stop
// at the first schedule that reaches the goal's f (a study's model: 13.2M nodes against 0.73M).
// Only a goal with positive patterns is judged: `goal not (Open ?_)` says nothing of a product.
void Checker::warn_held_unmatched() {
  const HeuristicChoice& h = out_.heuristic;
  if (!h.assembly || !out_.goal) return;
  const Pattern* first = nullptr;
  for (const Pattern& p : out_.goal->body.patterns) {
    if (p.negated) continue;
    if (may_unify(p, h.held)) return;
    if (!first) first = &p;
  }
  if (!first) return;
  Diagnostic& d = diags_.report(
      DiagKind::HeldUnmatched, h.held.loc,
      fmt::format("the held pattern {} matches none of the goal's patterns, so the estimate never sees the goal's "
                  "product at a robot and counts its last op as still to do, even once it is made; "
                  "hold the product in the pattern the goal names, or name the goal's fact here",
                  held_text_));
  d.notes.push_back({first->loc, fmt::format("the goal asks for {}", pattern_text(*first, out_.goal->body))});
}

// A delay computed from the graph's op time by arithmetic (`delay ?t * ?speed`): the assembly
// estimate charges each op its graph time (or `op_time`), which is a lower bound only when every
// factor is at least 1. `op_time T`, the least time any op takes, says what the estimate may assume.
void Checker::warn_scaled_delay(const ast::Rule& r, const Rule& rule) {
  const HeuristicChoice& h = out_.heuristic;
  if (!h.assembly || h.op_time || rule.delay.kind != Delay::Kind::Expr) return;
  SymbolId op_head = out_.symbols.find("Op");
  if (!op_head.valid()) return;
  std::vector<VarId> times;  // bound at an (Op G o kind parent weight time) pattern's time
  for (const Pattern& p : rule.body.patterns) {
    if (p.negated || p.terms.size() != 7 || p.terms[0].kind != Term::Kind::Const ||
        !(p.terms[0].value == Value::symbol(op_head)) || p.terms[6].kind != Term::Kind::Var)
      continue;
    times.push_back(p.terms[6].var);
  }
  if (times.empty()) return;
  const Expr& root = out_.expr(rule.delay.expr);
  double scale = rule.delay.plan ? *rule.delay.plan : rule.delay.fixed.mean();
  if (root.op == ExprOp::Var && scale >= 1) return;
  std::vector<VarId> used;
  collect_vars(out_, rule.delay.expr, used);
  for (VarId v : used) {
    if (std::find(times.begin(), times.end(), v) == times.end()) continue;
    const Variable& var = rule.body.vars[v.index()];
    diags_.report(
        DiagKind::ScaledDelay, r.delay.loc,
        fmt::format("rule '{}' computes its delay from the graph's op time ?{} by arithmetic, but the assembly "
                    "estimate charges each op its graph time, a lower bound only if the delay is never shorter; "
                    "give `op_time T` in the heuristic, T the least time an op can take, to keep schedules optimal",
                    rule.name, var.name));
    return;
  }
}

}  // namespace fas::sema
