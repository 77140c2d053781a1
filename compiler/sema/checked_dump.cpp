#include "sema/checked_dump.h"

#include <fmt/format.h>

namespace fas::sema {

namespace {

class Dumper {
 public:
  explicit Dumper(const Program& p) : p_(p) {}

  std::string run() {
    out_ += fmt::format("priorities {}\n", p_.priority_levels);
    out_ += "states\n";
    for (std::size_t i = 0; i < p_.shapes.size(); ++i)
      out_ += fmt::format("  #{} {}{}\n", i, shape(p_.shapes[i]), p_.shapes[i].from_stdlib ? " stdlib" : "");
    out_ += "init\n";
    for (const Fact& f : p_.init) {
      std::string t;
      for (const Value& v : f.fields) t += (t.empty() ? "" : " ") + v.to_string(p_.symbols);
      out_ += fmt::format("  ({}) state #{}\n", t, f.shape.value);
    }
    for (const Rule& r : p_.rules) rule(r);
    if (p_.goal) {
      out_ += "goal\n";
      body(p_.goal->body, "  ");
    }
    for (const andor::Graph& g : p_.graphs) out_ += andor::dump(g);
    return std::move(out_);
  }

 private:
  std::string shape(const Shape& s) {
    std::string t = "(";
    for (std::size_t i = 0; i < s.slots.size(); ++i) {
      const Slot& sl = s.slots[i];
      t += i ? " " : "";
      t += sl.is_const ? sl.constant.to_string(p_.symbols) : "?" + sl.name + ":" + std::string(type_name(sl.type));
    }
    return t + ")";
  }

  std::string var(const Body& b, VarId v) {
    return fmt::format("?{}#{}", b.vars[v.index()].name, v.value);
  }

  std::string expr(const Body& b, ExprId id) {
    const Expr& e = p_.expr(id);
    static constexpr std::string_view kOps[] = {"", "", "-", "+", "-", "*", "/", "%",
                                                "abs", "min", "max", "atan2", "sqrt", "floor"};
    switch (e.op) {
      case ExprOp::Const: return e.value.to_string(p_.symbols);
      case ExprOp::Var: return var(b, e.var);
      case ExprOp::Neg: return "-" + expr(b, e.lhs);
      case ExprOp::Abs:
      case ExprOp::Sqrt:
      case ExprOp::Floor: return fmt::format("{}({})", kOps[static_cast<std::size_t>(e.op)], expr(b, e.lhs));
      case ExprOp::Min:
      case ExprOp::Max:
      case ExprOp::Atan2:
        return fmt::format("{}({}, {})", kOps[static_cast<std::size_t>(e.op)], expr(b, e.lhs), expr(b, e.rhs));
      default:
        return fmt::format("({} {} {})", expr(b, e.lhs), kOps[static_cast<std::size_t>(e.op)], expr(b, e.rhs));
    }
  }

  std::string pattern(const Body& b, const Pattern& pt) {
    std::string t = pt.negated ? "not (" : "(";
    for (std::size_t i = 0; i < pt.terms.size(); ++i) {
      const Term& term = pt.terms[i];
      t += i ? " " : "";
      switch (term.kind) {
        case Term::Kind::Const: t += term.value.to_string(p_.symbols); break;
        case Term::Kind::Var: t += var(b, term.var); break;
        case Term::Kind::Wildcard: t += "?_"; break;
      }
    }
    t += ")";
    static constexpr std::string_view kCmp[] = {"==", "!=", "<", "<=", ">", ">="};
    for (const Test& test : pt.tests)
      t += fmt::format(" where {} {} {}", expr(b, test.lhs), kCmp[static_cast<std::size_t>(test.op)], expr(b, test.rhs));
    t += fmt::format(" state #{}", pt.shape.value);
    if (pt.fact_var.valid()) t += " as " + var(b, pt.fact_var);
    if (pt.from_delay) t += " (delay lookup)";
    return t;
  }

  std::string tuple(const Body& b, const Tuple& t) {
    std::string s = "(";
    for (std::size_t i = 0; i < t.fields.size(); ++i) s += (i ? " " : "") + expr(b, t.fields[i]);
    s += ")";
    if (t.shape.valid()) s += fmt::format(" state #{}", t.shape.value);
    return s;
  }

  void body(const Body& b, std::string_view ind) {
    std::string vars;
    for (std::size_t i = 0; i < b.vars.size(); ++i) {
      const Variable& v = b.vars[i];
      vars += fmt::format(" {}:{}{}", var(b, VarId::from_index(i)), v.is_fact ? "fact" : type_name(v.type),
                          v.local ? " local" : "");
    }
    out_ += fmt::format("{}vars{}\n", ind, vars);
    for (std::size_t i = 0; i < b.patterns.size(); ++i)
      out_ += fmt::format("{}p{} {}\n", ind, i, pattern(b, b.patterns[i]));
    static constexpr std::string_view kCmp[] = {"==", "!=", "<", "<=", ">", ">="};
    for (const Test& t : b.tests)
      out_ += fmt::format("{}test {} {} {}\n", ind, expr(b, t.lhs), kCmp[static_cast<std::size_t>(t.op)], expr(b, t.rhs));
  }

  void rule(const Rule& r) {
    out_ += fmt::format("rule {} priority {}\n", r.name, r.priority);
    body(r.body, "  ");
    if (!r.deletes.empty()) {
      out_ += "  delete";
      for (auto i : r.deletes) out_ += fmt::format(" p{}", i);
      out_ += "\n";
    }
    for (const Tuple& t : r.adds) out_ += fmt::format("  add {}\n", tuple(r.body, t));
    for (const Tuple& t : r.actions) out_ += fmt::format("  action {}\n", tuple(r.body, t));
    if (r.delay.kind == Delay::Kind::Expr && r.delay.fixed.kind != DistributionKind::Constant)
      out_ += fmt::format("  delay {} * {}\n", expr(r.body, r.delay.expr), r.delay.fixed.to_string());
    else if (r.delay.kind == Delay::Kind::Expr) out_ += fmt::format("  delay {}\n", expr(r.body, r.delay.expr));
    else out_ += fmt::format("  delay {}\n", r.delay.fixed.to_string());
    if (r.delay.plan) out_ += fmt::format("  plan {}\n", *r.delay.plan);
    if (r.unconditional)
      out_ += fmt::format("  unconditional every {}{}\n", r.period.to_string(),
                          r.period_plan ? fmt::format(" plan {}", *r.period_plan) : "");
  }

  const Program& p_;
  std::string out_;
};

}  // namespace

std::string dump(const Program& program) { return Dumper(program).run(); }

}  // namespace fas::sema
