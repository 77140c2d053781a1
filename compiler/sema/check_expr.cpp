// Expressions: variables resolved, types checked, constant parts folded.
#include <cmath>

#include <fmt/format.h>

#include "ast/ast_dump.h"
#include "match/eval.h"
#include "sema/checker.h"

namespace fas::sema {

namespace {

std::string_view use_text(Use use) {
  switch (use) {
    case Use::Test: return "a comparison";
    case Use::Add: return "an added fact";
    case Use::Action: return "an action";
    case Use::Delay: return "a delay";
    case Use::Period: return "a period";
    case Use::Init: return "an initial fact";
    case Use::Param: return "a distribution's parameter";
  }
  return "";
}

bool numeric(Type t) { return t == Type::Any || t == Type::Int || t == Type::Num; }

}  // namespace

// The math functions of expressions, as CLIPS has them.
struct Builtin {
  std::string_view name;
  ExprOp op;
  fas::ExprOp runtime;
  int arity;
};
constexpr Builtin kBuiltins[] = {
    {"abs", ExprOp::Abs, fas::ExprOp::Abs, 1},       {"min", ExprOp::Min, fas::ExprOp::Min, 2},
    {"max", ExprOp::Max, fas::ExprOp::Max, 2},       {"atan2", ExprOp::Atan2, fas::ExprOp::Atan2, 2},
    {"sqrt", ExprOp::Sqrt, fas::ExprOp::Sqrt, 1},    {"floor", ExprOp::Floor, fas::ExprOp::Floor, 1},
};

namespace {
const Builtin* find_builtin(std::string_view name) {
  for (const Builtin& b : kBuiltins)
    if (b.name == name) return &b;
  return nullptr;
}
}  // namespace

ExprId Checker::add_expr(Expr e) {
  out_.exprs.push_back(e);
  return ExprId::from_index(out_.exprs.size() - 1);
}

std::string Checker::tuple_text(const ast::Tuple& t) const {
  std::string out = "(";
  for (std::size_t i = 0; i < t.fields.size(); ++i)
    out += (i ? " " : "") + ast::expr_text(*file_, t.fields[i]);
  return out + ")";
}

std::optional<Value> Checker::constant(ast::ExprId id, Use use) {
  // A literal is its value (check_expr would add it as an expression, and this drop it again):
  // a data file's every field.
  if (const ast::Expr& e = file_->expr(id); e.kind == ast::ExprKind::Literal) return intern(e.lit);
  std::size_t mark = out_.exprs.size();
  auto e = check_expr(id, nullptr, use);
  std::optional<Value> v;
  if (e && out_.expr(*e).op == ExprOp::Const) v = out_.expr(*e).value;
  out_.exprs.resize(mark);  // a constant is kept as a value, not as an expression
  return v;
}

std::optional<ExprId> Checker::check_expr(ast::ExprId id, Scope* scope, Use use) {
  const ast::Expr& e = file_->expr(id);
  switch (e.kind) {
    case ast::ExprKind::Literal: {
      Value v = intern(e.lit);
      return add_expr(Expr{ExprOp::Const, type_of(v), v, {}, {}, {}});
    }
    case ast::ExprKind::Wildcard:
      diags_.report(DiagKind::MisplacedWildcard, e.loc,
                    fmt::format("?_ matches anything in a pattern; it has no value in {}", use_text(use)));
      return std::nullopt;
    case ast::ExprKind::Var: {
      std::optional<VarId> v = scope ? scope->find(e.name()) : std::nullopt;
      if (!v) {
        if (use == Use::Init)
          diags_.report(DiagKind::NonGroundFact, e.loc,
                        fmt::format("an initial fact holds constants only, not ?{}", e.name()));
        else if (use == Use::Param)
          diags_.report(DiagKind::InvalidDistribution, e.loc,
                        "a distribution's parameters and a plan value are constants, without variables");
        else if (use == Use::Period)
          diags_.report(DiagKind::InvalidPeriod, e.loc,
                        "the period of an unconditional rule is a constant or a distribution, without variables");
        else
          diags_.report(DiagKind::UnboundVariable, e.loc,
                        fmt::format("?{} is not bound by any precondition (a `not` pattern binds nothing)", e.name()));
        return std::nullopt;
      }
      const Variable& var = scope->body->vars[v->index()];
      if (var.is_fact) {
        diags_.report(DiagKind::FactVariableMisuse, e.loc,
                      fmt::format("?{} names a matched fact, not a value; it can only be deleted", e.name()));
        return std::nullopt;
      }
      return add_expr(Expr{ExprOp::Var, var.type, Value::integer(0), *v, {}, {}});
    }
    case ast::ExprKind::Call: {
      if (const Builtin* b = find_builtin(e.name())) return check_call(e, *b, scope, use);
      auto sig = find_distribution(e.name());
      if (!sig)
        diags_.report(DiagKind::UnknownFunction, e.loc,
                      fmt::format("unknown function '{}' (abs, min, max, atan2, sqrt, floor, and the "
                                  "distributions uniform, gauss, triangular and exponential)", e.name()));
      else
        diags_.report(DiagKind::InvalidDistribution, e.loc,
                      fmt::format("a distribution stands alone as a delay or a period, not in {}", use_text(use)));
      return std::nullopt;
    }
    case ast::ExprKind::Neg: {
      auto operand = check_expr(e.lhs, scope, use);
      if (!operand) return std::nullopt;
      Expr x = out_.expr(*operand);
      if (!numeric(x.type)) {
        diags_.report(DiagKind::TypeMismatch, e.loc,
                      fmt::format("'-' negates a number, not a value of type {}", type_name(x.type)));
        return std::nullopt;
      }
      if (x.op == ExprOp::Const) {
        out_.exprs.pop_back();
        Value v = x.value.kind() == ValueKind::Int ? Value::integer(-x.value.as_int())
                                                   : Value::decimal(-x.value.as_decimal());
        return add_expr(Expr{ExprOp::Const, x.type, v, {}, {}, {}});
      }
      return add_expr(Expr{ExprOp::Neg, x.type, Value::integer(0), {}, *operand, {}});
    }
    case ast::ExprKind::Binary: break;
  }

  auto lhs = check_expr(e.lhs, scope, use);
  auto rhs = check_expr(e.rhs, scope, use);
  if (!lhs || !rhs) return std::nullopt;
  const Expr a = out_.expr(*lhs), b = out_.expr(*rhs);
  static constexpr std::string_view kOps = "+-*/%";
  char op = kOps[static_cast<std::size_t>(e.op)];
  for (const Expr* x : {&a, &b})
    if (!numeric(x->type)) {
      diags_.report(DiagKind::TypeMismatch, e.loc,
                    fmt::format("'{}' computes with numbers, not with a value of type {}", op, type_name(x->type)));
      return std::nullopt;
    }
  ExprOp xop = e.op == ast::BinOp::Add ? ExprOp::Add
             : e.op == ast::BinOp::Sub ? ExprOp::Sub
             : e.op == ast::BinOp::Mul ? ExprOp::Mul
             : e.op == ast::BinOp::Div ? ExprOp::Div
                                       : ExprOp::Mod;
  // `/` always gives a decimal (as in CLIPS); `%` takes integers; the rest keep integers integral.
  Type t = xop == ExprOp::Div ? Type::Num
         : (a.type == Type::Int && b.type == Type::Int) ? Type::Int
         : (a.type == Type::Any || b.type == Type::Any) ? Type::Any
                                                        : Type::Num;
  if (xop == ExprOp::Mod) {
    if (a.type == Type::Num || b.type == Type::Num) {
      diags_.report(DiagKind::TypeMismatch, e.loc, "'%' takes integers");
      return std::nullopt;
    }
    t = Type::Int;
  }
  if ((xop == ExprOp::Div || xop == ExprOp::Mod) && b.op == ExprOp::Const && b.value.as_number() == 0) {
    diags_.report(DiagKind::DivisionByZero, e.loc, fmt::format("'{}' by the constant zero", op));
    return std::nullopt;
  }
  if (a.op == ExprOp::Const && b.op == ExprOp::Const) {
    // Folded by the runtime's own arithmetic, so compile time and run time cannot disagree.
    fas::ExprOp run_op = xop == ExprOp::Add   ? fas::ExprOp::Add
                         : xop == ExprOp::Sub ? fas::ExprOp::Sub
                         : xop == ExprOp::Mul ? fas::ExprOp::Mul
                         : xop == ExprOp::Div ? fas::ExprOp::Div
                                              : fas::ExprOp::Mod;
    EvalResult r = detail::arith(run_op, a.value, b.value);
    if (!r.ok()) {
      diags_.report(DiagKind::NumberOutOfRange, e.loc, fmt::format("this constant computation fails: {}", eval_error_text(r.error)));
      return std::nullopt;
    }
    out_.exprs.resize(out_.exprs.size() - 2);
    return add_expr(Expr{ExprOp::Const, type_of(r.value), r.value, {}, {}, {}});
  }
  return add_expr(Expr{xop, t, Value::integer(0), {}, *lhs, *rhs});
}

std::optional<ExprId> Checker::check_call(const ast::Expr& e, const Builtin& b, Scope* scope, Use use) {
  if (static_cast<int>(e.args.size()) != b.arity) {
    diags_.report(DiagKind::WrongArgumentCount, e.loc,
                  fmt::format("{} takes {} argument{}, not {}", b.name, b.arity, b.arity == 1 ? "" : "s", e.args.size()));
    return std::nullopt;
  }
  std::vector<ExprId> args;
  for (ast::ExprId a : e.args) {
    auto x = check_expr(a, scope, use);
    if (!x) return std::nullopt;
    if (!numeric(out_.expr(*x).type)) {
      diags_.report(DiagKind::TypeMismatch, file_->expr(a).loc,
                    fmt::format("{} takes numbers, not a value of type {}", b.name, type_name(out_.expr(*x).type)));
      return std::nullopt;
    }
    args.push_back(*x);
  }
  const Expr lhs = out_.expr(args[0]);
  const Expr rhs = out_.expr(args.size() > 1 ? args[1] : args[0]);
  bool ints = lhs.type == Type::Int && rhs.type == Type::Int;
  Type t = b.op == ExprOp::Floor ? Type::Int
         : (b.op == ExprOp::Abs || b.op == ExprOp::Min || b.op == ExprOp::Max)
             ? (ints ? Type::Int : (lhs.type == Type::Any || rhs.type == Type::Any) ? Type::Any : Type::Num)
             : Type::Num;
  if (lhs.op == ExprOp::Const && rhs.op == ExprOp::Const) {
    EvalResult r = detail::function(b.runtime, lhs.value, rhs.value);
    if (!r.ok()) {
      diags_.report(DiagKind::NumberOutOfRange, e.loc, fmt::format("{}: {}", b.name, eval_error_text(r.error)));
      return std::nullopt;
    }
    out_.exprs.resize(out_.exprs.size() - args.size());
    return add_expr(Expr{ExprOp::Const, type_of(r.value), r.value, {}, {}, {}});
  }
  return add_expr(Expr{b.op, t, Value::integer(0), {}, args[0], args.size() > 1 ? args[1] : ExprId()});
}

std::optional<Distribution> Checker::check_distribution(const ast::Expr& call) {
  auto sig = find_distribution(call.name());
  if (!sig) {
    diags_.report(DiagKind::UnknownFunction, call.loc,
                  fmt::format("unknown distribution '{}' (uniform, gauss, triangular or exponential)", call.name()));
    return std::nullopt;
  }
  if (static_cast<int>(call.args.size()) != sig->arity) {
    diags_.report(DiagKind::WrongArgumentCount, call.loc,
                  fmt::format("{} takes {} parameter{}, not {}", call.name(), sig->arity,
                              sig->arity == 1 ? "" : "s", call.args.size()));
    return std::nullopt;
  }
  double p[3] = {0, 0, 0};
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    auto v = constant(call.args[i], Use::Param);
    if (!v) return std::nullopt;
    if (!v->is_number()) {
      diags_.report(DiagKind::InvalidDistribution, file_->expr(call.args[i]).loc,
                    fmt::format("the parameters of {} are numbers", call.name()));
      return std::nullopt;
    }
    p[i] = v->as_number();
  }
  Distribution d{sig->kind, p[0], p[1], p[2]};
  if (auto why = d.invalid_reason()) {
    diags_.report(DiagKind::InvalidDistribution, call.loc, *why);
    return std::nullopt;
  }
  return d;
}

}  // namespace fas::sema
