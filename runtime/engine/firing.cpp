#include "engine/firing.h"

#include <algorithm>
#include <cmath>

#include <boost/container/small_vector.hpp>
#include <fmt/format.h>

#include "detail/network_dump.h"
#include "engine/chain_session.h"
#include "match/eval.h"
#include "native/native_module.h"

namespace fas {

Time plan_delay(const Rule& rule) { return Time::from_units(rule.delay.plan_value()).value_or(Time()); }

Time plan_period(const Rule& rule) {
  return std::max(Time::from_units(rule.period_value()).value_or(Time::infinity()), Time::ticks(1));
}

Time arrival_time(const Rule& rule, Time now, Time delay) {
  if (auto t = Time::checked_add(now, delay)) return *t;
  throw RunError(rule.name, fmt::format("rule {}: its adds would arrive at {} + {}, past the largest time {}", rule.name, now.text(),
                             delay.text(), Time::ticks(Time::kMaxTicks).text()));
}

Time first_tick_from(Time at, Time period, Time now) {
  if (at >= now || !now.finite()) return at;
  std::int64_t steps = (now - at).div_ceil(period.ticks()).ticks();
  std::int64_t add;
  if (__builtin_mul_overflow(steps, period.ticks(), &add)) return Time::infinity();
  return at + Time::ticks(add);
}

namespace {

// The right-hand side of `a`'s firing from the generated code, into `out`'s tuples and `delay`;
// false when an expression cannot be computed.
bool native_firing(const NativeModule& m, const Rule& rule, std::size_t n, const WorkingMemory& wm, const Activation& a,
                   EvaluatedFiring& out, Value& delay) {
  if (out.computed.size() < n) out.computed.resize(n, Value::integer(0));
  if (!m.evaluate(a, wm, {out.computed.data(), n}, delay)) return false;
  const Value* v = out.computed.data();
  for (auto [ts, into] : {std::pair{&rule.adds, &out.adds}, std::pair{&rule.actions, &out.actions}})
    for (const Template& t : *ts) {
      into->push_back({v, t.fields.size()});
      v += t.fields.size();
    }
  return true;
}

}  // namespace

std::vector<FiringShape> firing_shapes(const CompiledRules& rs) {
  std::vector<FiringShape> out;
  out.reserve(rs.rules.size());
  for (const Rule& r : rs.rules) out.push_back(FiringShape{static_cast<std::uint32_t>(rhs_fields(r)), plan_delay(r)});
  return out;
}

void evaluate_firing(const CompiledRules& rs, const WorkingMemory& wm, const Activation& a, EvaluatedFiring& out,
                     const FiringShape* shape) {
  const Rule& rule = rs.rule(a.rule);
  std::span<const FactId> facts(a.facts.data(), a.facts.size());
  auto at = [&](std::uint16_t level) { return facts[level]; };
  auto value = [&](ExprId e, std::string_view what) {
    EvalResult r = eval(rs.exprs, wm, e, at);
    if (!r.ok())
      throw RunError(rule.name, fmt::format("rule {}: {} computing {} {}", rule.name, eval_error_text(r.error), what,
                                 expr_text(rs.exprs, rs.symbols, e)));
    return r.value;
  };
  out.adds.clear();
  out.actions.clear();
  Value d = Value::integer(0);
  // With a native module the generated code computes the right-hand side; where it cannot (an
  // expression fails), the interpreter does it again and reports the failure as always.
  bool computed = rs.native && native_firing(*rs.native, rule, shape ? shape->rhs_fields : rhs_fields(rule), wm, a, out, d);
  if (!computed) {
    auto tuples = [&](const std::vector<Template>& ts, FactList& into, std::string_view what) {
      for (const Template& t : ts) {
        std::span<Value> fields = into.add(t.fields.size());
        for (std::size_t i = 0; i < fields.size(); ++i) fields[i] = value(t.fields[i], what);
      }
    };
    tuples(rule.adds, out.adds, "an added fact:");
    tuples(rule.actions, out.actions, "an action:");
    if (rule.delay.kind == Delay::Kind::Expr) d = value(rule.delay.expr, "the delay");
  }
  if (rule.delay.kind == Delay::Kind::Expr) {
    double scale = rule.delay.plan_value();
    std::optional<Time> t = d.is_number() ? Time::from_units(d.as_number() * scale) : std::nullopt;
    if (!t || *t < Time())
      throw RunError(rule.name, fmt::format("rule {}: the delay {} is not a non-negative number of time units up to {}", rule.name,
                                 d.to_string(rs.symbols), Time::ticks(Time::kMaxTicks).text()));
    out.delay = *t;
  } else {
    out.delay = shape ? shape->plan_delay : plan_delay(rule);
  }
  out.deletes.clear();
  for (std::uint16_t level : rule.deletes) {
    FactId f = facts[level];
    // A fact matched by two deleted patterns is deleted once.
    if (std::find(out.deletes.begin(), out.deletes.end(), f) == out.deletes.end()) out.deletes.push_back(f);
  }
}

}  // namespace fas
