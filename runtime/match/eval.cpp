#include "match/eval.h"

#include <algorithm>
#include <cmath>

namespace fas {

std::string_view eval_error_text(EvalError e) {
  switch (e) {
    case EvalError::None: return "";
    case EvalError::NotANumber: return "arithmetic or ordering on a value that is not a number";
    case EvalError::Overflow: return "integer overflow";
    case EvalError::DivisionByZero: return "division by zero";
    case EvalError::NotAnInteger: return "'%' of a decimal";
    case EvalError::NotFinite: return "a decimal result that is not finite (infinity or NaN)";
  }
  return "";
}

namespace detail {

EvalResult arith(ExprOp op, const Value& a, const Value& b) {
  if (!a.is_number() || !b.is_number()) return {a, EvalError::NotANumber};
  if (op == ExprOp::Mod) {
    if (a.kind() != ValueKind::Int || b.kind() != ValueKind::Int) return {a, EvalError::NotAnInteger};
    if (b.as_int() == 0) return {a, EvalError::DivisionByZero};
    if (b.as_int() == -1) return {Value::integer(0)};
    return {Value::integer(a.as_int() % b.as_int())};
  }
  if (op == ExprOp::Div) {
    if (b.as_number() == 0) return {a, EvalError::DivisionByZero};
    return finite(Value::decimal(a.as_number() / b.as_number()));
  }
  if (a.kind() == ValueKind::Int && b.kind() == ValueKind::Int) {
    std::int64_t r = 0;
    bool overflow = op == ExprOp::Add   ? __builtin_add_overflow(a.as_int(), b.as_int(), &r)
                    : op == ExprOp::Sub ? __builtin_sub_overflow(a.as_int(), b.as_int(), &r)
                                        : __builtin_mul_overflow(a.as_int(), b.as_int(), &r);
    if (overflow) return {a, EvalError::Overflow};
    return {Value::integer(r)};
  }
  double x = a.as_number(), y = b.as_number();
  return finite(Value::decimal(op == ExprOp::Add ? x + y : op == ExprOp::Sub ? x - y : x * y));
}

EvalResult function(ExprOp op, const Value& a, const Value& b) {
  if (!a.is_number() || !b.is_number()) return {a, EvalError::NotANumber};
  bool ints = a.kind() == ValueKind::Int && b.kind() == ValueKind::Int;
  switch (op) {
    case ExprOp::Abs:
      if (a.kind() == ValueKind::Int) {
        if (a.as_int() == INT64_MIN) return {a, EvalError::Overflow};
        return {Value::integer(a.as_int() < 0 ? -a.as_int() : a.as_int())};
      }
      return finite(Value::decimal(std::fabs(a.as_decimal())));
    case ExprOp::Min:
      if (ints) return {Value::integer(std::min(a.as_int(), b.as_int()))};
      return finite(Value::decimal(std::min(a.as_number(), b.as_number())));
    case ExprOp::Max:
      if (ints) return {Value::integer(std::max(a.as_int(), b.as_int()))};
      return finite(Value::decimal(std::max(a.as_number(), b.as_number())));
    case ExprOp::Atan2: return finite(Value::decimal(std::atan2(a.as_number(), b.as_number())));
    case ExprOp::Sqrt:
      if (a.as_number() < 0) return {a, EvalError::NotANumber};
      return finite(Value::decimal(std::sqrt(a.as_number())));
    case ExprOp::Floor: {
      if (a.kind() == ValueKind::Int) return {a};
      double f = std::floor(a.as_decimal());
      if (!(f >= -9.2e18 && f <= 9.2e18)) return {a, EvalError::Overflow};
      return {Value::integer(static_cast<std::int64_t>(f))};
    }
    default: return {a, EvalError::NotANumber};
  }
}

bool compare(ExprOp op, const Value& a, const Value& b, EvalError& error) {
  if (op == ExprOp::Eq) return a == b;
  if (op == ExprOp::Ne) return !(a == b);
  if (!a.is_number() || !b.is_number()) {
    error = EvalError::NotANumber;
    return false;
  }
  auto order = [op](auto x, auto y) {
    switch (op) {
      case ExprOp::Lt: return x < y;
      case ExprOp::Le: return x <= y;
      case ExprOp::Gt: return x > y;
      case ExprOp::Ge: return x >= y;
      default: return false;
    }
  };
  // Two integers compare exactly; a decimal makes it a comparison of doubles.
  if (a.kind() == ValueKind::Int && b.kind() == ValueKind::Int) return order(a.as_int(), b.as_int());
  return order(a.as_number(), b.as_number());
}

}  // namespace detail
}  // namespace fas
