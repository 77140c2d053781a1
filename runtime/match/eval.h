// Evaluates the rule set's expressions over one match. `fact_at(level)` gives the FactId at a
// level of the match. Arithmetic: integers stay integers (overflow is an error), `/` gives a
// decimal, `%` takes integers; `==`/`!=` compare kind and content, the orderings numbers.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

#include "detail/compiled_rules.h"
#include "detail/working_memory.h"

namespace fas {

enum class EvalError : std::uint8_t { None, NotANumber, Overflow, DivisionByZero, NotAnInteger, NotFinite };
std::string_view eval_error_text(EvalError e);

struct EvalResult {
  Value value = Value::integer(0);
  EvalError error = EvalError::None;
  [[nodiscard]] bool ok() const { return error == EvalError::None; }
};

namespace detail {
// A decimal result is finite, or the computation fails: infinity and NaN never become facts.
inline EvalResult finite(Value v) {
  if (v.kind() == ValueKind::Decimal && !std::isfinite(v.as_decimal())) return {v, EvalError::NotFinite};
  return {v};
}
EvalResult arith(ExprOp op, const Value& a, const Value& b);
EvalResult function(ExprOp op, const Value& a, const Value& b);
bool compare(ExprOp op, const Value& a, const Value& b, EvalError& error);
}  // namespace detail

template <class FactAt>
EvalResult eval(std::span<const Expr> exprs, const WorkingMemory& wm, ExprId id, const FactAt& fact_at) {
  const Expr& e = exprs[id.index()];
  switch (e.op) {
    case ExprOp::Const: return {e.value};
    case ExprOp::Slot: return {wm.fields(fact_at(e.slot.level))[e.slot.field]};
    case ExprOp::Abs:
    case ExprOp::Sqrt:
    case ExprOp::Floor: {
      EvalResult x = eval(exprs, wm, e.lhs, fact_at);
      if (!x.ok()) return x;
      return detail::function(e.op, x.value, x.value);
    }
    case ExprOp::Neg: {
      EvalResult x = eval(exprs, wm, e.lhs, fact_at);
      if (!x.ok()) return x;
      if (x.value.kind() == ValueKind::Int) {
        if (x.value.as_int() == INT64_MIN) return {x.value, EvalError::Overflow};
        return {Value::integer(-x.value.as_int())};
      }
      if (x.value.kind() == ValueKind::Decimal) return detail::finite(Value::decimal(-x.value.as_decimal()));
      return {x.value, EvalError::NotANumber};
    }
    default: break;
  }
  EvalResult a = eval(exprs, wm, e.lhs, fact_at);
  if (!a.ok()) return a;
  EvalResult b = eval(exprs, wm, e.rhs, fact_at);
  if (!b.ok()) return b;
  if (is_function(e.op)) return detail::function(e.op, a.value, b.value);
  if (is_comparison(e.op)) {
    EvalError err = EvalError::None;
    bool r = detail::compare(e.op, a.value, b.value, err);
    return {Value::integer(r ? 1 : 0), err};
  }
  return detail::arith(e.op, a.value, b.value);
}

// A filter holds when it evaluates to true; one that cannot be computed (a symbol where a
// number is compared) does not hold.
template <class FactAt>
bool holds(std::span<const Expr> exprs, const WorkingMemory& wm, ExprId id, const FactAt& fact_at) {
  EvalResult r = eval(exprs, wm, id, fact_at);
  return r.ok() && r.value.as_int() != 0;
}

}  // namespace fas
