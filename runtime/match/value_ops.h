// The arithmetic, functions and comparisons of expressions, on any value type shaped like
// fas::Value (integer(), decimal(), is_int(), is_number(), as_int(), as_decimal(), as_number(),
// ==). One definition for the interpreter (match/eval.h), the checker's constant folding and the
// code the native back end generates (which copies this header beside its sources, so it reads
// nothing but the standard library). Integers stay integers (overflow is an error), `/` gives a
// decimal, `%` takes integers; `==`/`!=` compare kind and content, the orderings numbers; a
// decimal result is finite, or the computation fails: infinity and NaN never become facts.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fas::value_ops {

enum class Error : std::uint8_t { None, NotANumber, Overflow, DivisionByZero, NotAnInteger, NotFinite };

// The operations, in the order of detail/expr_ops.def after its Const and Slot.
enum class Op : std::uint8_t { Neg, Add, Sub, Mul, Div, Mod, Eq, Ne, Lt, Le, Gt, Ge, Abs, Min, Max, Atan2, Sqrt, Floor };

template <class V>
struct Result {
  V value = V::integer(0);
  Error error = Error::None;
  [[nodiscard]] bool ok() const { return error == Error::None; }
};

template <class V>
Result<V> finite(V v) {
  if (!v.is_int() && v.is_number() && !std::isfinite(v.as_decimal())) return {v, Error::NotFinite};
  return {v};
}

template <class V>
Result<V> negate(const V& x) {
  if (x.is_int()) {
    if (x.as_int() == INT64_MIN) return {x, Error::Overflow};
    return {V::integer(-x.as_int())};
  }
  if (x.is_number()) return finite(V::decimal(-x.as_decimal()));
  return {x, Error::NotANumber};
}

// Add, Sub, Mul, Div, Mod.
template <class V>
Result<V> arith(Op op, const V& a, const V& b) {
  if (!a.is_number() || !b.is_number()) return {a, Error::NotANumber};
  if (op == Op::Mod) {
    if (!a.is_int() || !b.is_int()) return {a, Error::NotAnInteger};
    if (b.as_int() == 0) return {a, Error::DivisionByZero};
    if (b.as_int() == -1) return {V::integer(0)};
    return {V::integer(a.as_int() % b.as_int())};
  }
  if (op == Op::Div) {
    if (b.as_number() == 0) return {a, Error::DivisionByZero};
    return finite(V::decimal(a.as_number() / b.as_number()));
  }
  if (a.is_int() && b.is_int()) {
    std::int64_t r = 0;
    bool overflow = op == Op::Add   ? __builtin_add_overflow(a.as_int(), b.as_int(), &r)
                    : op == Op::Sub ? __builtin_sub_overflow(a.as_int(), b.as_int(), &r)
                                    : __builtin_mul_overflow(a.as_int(), b.as_int(), &r);
    if (overflow) return {a, Error::Overflow};
    return {V::integer(r)};
  }
  double x = a.as_number(), y = b.as_number();
  return finite(V::decimal(op == Op::Add ? x + y : op == Op::Sub ? x - y : x * y));
}

// Abs, Min, Max, Atan2, Sqrt, Floor (one-operand functions read `a`).
template <class V>
Result<V> function(Op op, const V& a, const V& b) {
  if (!a.is_number() || !b.is_number()) return {a, Error::NotANumber};
  bool ints = a.is_int() && b.is_int();
  switch (op) {
    case Op::Abs:
      if (a.is_int()) {
        if (a.as_int() == INT64_MIN) return {a, Error::Overflow};
        return {V::integer(a.as_int() < 0 ? -a.as_int() : a.as_int())};
      }
      return finite(V::decimal(std::fabs(a.as_decimal())));
    case Op::Min:
      if (ints) return {V::integer(std::min(a.as_int(), b.as_int()))};
      return finite(V::decimal(std::min(a.as_number(), b.as_number())));
    case Op::Max:
      if (ints) return {V::integer(std::max(a.as_int(), b.as_int()))};
      return finite(V::decimal(std::max(a.as_number(), b.as_number())));
    case Op::Atan2: return finite(V::decimal(std::atan2(a.as_number(), b.as_number())));
    case Op::Sqrt:
      if (a.as_number() < 0) return {a, Error::NotANumber};
      return finite(V::decimal(std::sqrt(a.as_number())));
    case Op::Floor: {
      if (a.is_int()) return {a};
      double f = std::floor(a.as_decimal());
      if (!(f >= -9.2e18 && f <= 9.2e18)) return {a, Error::Overflow};
      return {V::integer(static_cast<std::int64_t>(f))};
    }
    default: return {a, Error::NotANumber};
  }
}

// Eq, Ne, Lt, Le, Gt, Ge. An ordering of something that is not a number sets `error`.
template <class V>
bool compare(Op op, const V& a, const V& b, Error& error) {
  if (op == Op::Eq) return a == b;
  if (op == Op::Ne) return !(a == b);
  if (!a.is_number() || !b.is_number()) {
    error = Error::NotANumber;
    return false;
  }
  auto order = [op](auto x, auto y) {
    switch (op) {
      case Op::Lt: return x < y;
      case Op::Le: return x <= y;
      case Op::Gt: return x > y;
      case Op::Ge: return x >= y;
      default: return false;
    }
  };
  // Two integers compare exactly; a decimal makes it a comparison of doubles.
  if (a.is_int() && b.is_int()) return order(a.as_int(), b.as_int());
  return order(a.as_number(), b.as_number());
}

}  // namespace fas::value_ops
