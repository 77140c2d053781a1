#include <fmt/format.h>

#include "detail/network_dump.h"
#include "ir/rule_ir.h"

namespace fas::ir {

namespace {

std::string templ(const Program& p, const Template& t) {
  std::string out = "(";
  for (std::size_t i = 0; i < t.fields.size(); ++i) out += (i ? " " : "") + expr_text(p.exprs, p.symbols, t.fields[i]);
  return out + ")";
}

void rule(std::string& out, const Program& p, const Rule& r) {
  out += r.is_goal ? "goal\n" : fmt::format("rule {} priority {}{}\n", r.name, r.info.priority, r.never ? " never" : "");
  if (!r.info.vars.empty()) {
    out += "  vars";
    for (const VarInfo& v : r.info.vars) out += fmt::format(" ?{}=L{}[{}]", v.name, v.slot.level, v.slot.field);
    out += "\n";
  }
  for (std::size_t l = 0; l < r.conditions.size(); ++l) {
    const Condition& c = r.conditions[l];
    AlphaNode a{c.arity, c.consts, c.sames, {}};
    out += fmt::format("  L{} {} {}", l, c.negated ? "not" : "match", alpha_text(a, p.symbols));
    for (const JoinTest& j : c.joins) out += fmt::format(" L{}[{}]==[{}]", j.left.level, j.left.field, j.right_field);
    for (ExprId f : c.filters) out += " filter " + expr_text(p.exprs, p.symbols, f);
    out += "\n";
  }
  if (r.is_goal) return;
  const fas::Rule& i = r.info;
  if (!i.deletes.empty()) {
    out += "  delete";
    for (auto l : i.deletes) out += fmt::format(" L{}", l);
    out += "\n";
  }
  for (const Template& t : i.adds) out += "  add " + templ(p, t) + "\n";
  for (const Template& t : i.actions) out += "  action " + templ(p, t) + "\n";
  out += "  delay " + (i.delay.kind == Delay::Kind::Expr ? expr_text(p.exprs, p.symbols, i.delay.expr)
                                                          : i.delay.fixed.to_string());
  if (i.delay.kind == Delay::Kind::Expr && i.delay.stochastic()) out += " * " + i.delay.fixed.to_string();
  if (i.delay.plan) out += fmt::format(" plan {}", *i.delay.plan);
  out += "\n";
  if (i.unconditional) out += "  unconditional every " + i.period.to_string() + "\n";
}

}  // namespace

std::string dump(const Program& p) {
  std::string out;
  for (const Rule& r : p.rules) rule(out, p, r);
  if (p.goal) rule(out, p, *p.goal);
  return out;
}

}  // namespace fas::ir
