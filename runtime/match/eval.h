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
#include "match/value_ops.h"

namespace fas {

// The operations themselves: match/value_ops.h (shared with the native back end's code).
using EvalError = value_ops::Error;
std::string_view eval_error_text(EvalError e);
using EvalResult = value_ops::Result<Value>;

namespace detail {
constexpr value_ops::Op ops_op(ExprOp op) { return static_cast<value_ops::Op>(static_cast<int>(op) - static_cast<int>(ExprOp::Neg)); }
static_assert(ops_op(ExprOp::Floor) == value_ops::Op::Floor && ops_op(ExprOp::Eq) == value_ops::Op::Eq);
inline EvalResult finite(Value v) { return value_ops::finite(v); }
inline EvalResult arith(ExprOp op, const Value& a, const Value& b) { return value_ops::arith(ops_op(op), a, b); }
inline EvalResult function(ExprOp op, const Value& a, const Value& b) { return value_ops::function(ops_op(op), a, b); }
inline bool compare(ExprOp op, const Value& a, const Value& b, EvalError& error) {
  return value_ops::compare(ops_op(op), a, b, error);
}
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
      return value_ops::negate(x.value);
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
