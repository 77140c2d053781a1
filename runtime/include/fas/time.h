// Times and durations of the environment (system time, delays, periods, makespans, the search's
// g, h and bounds), kept exactly: an integer count of ticks of 10^-9 time units. Sums of decimal
// durations in floating point miss by an ulp (1.4 + 1.4 + 1.4 != 4.2), and a search that compares
// them could stall on a bound that never rises past such a sum; integer ticks add exactly.
// A duration is rounded to the nearest tick once, when it is computed.
#pragma once

#include <compare>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace fas {

class Time {
 public:
  static constexpr std::int64_t kTicksPerUnit = 1'000'000'000;
  // The largest finite time: about 9.2e9 units (292 years in seconds).
  static constexpr std::int64_t kMaxTicks = std::numeric_limits<std::int64_t>::max() - 1;

  constexpr Time() = default;
  static constexpr Time ticks(std::int64_t t) { return Time(t); }
  static constexpr Time infinity() { return Time(std::numeric_limits<std::int64_t>::max()); }
  // `units` rounded to the nearest tick; nothing when it is not finite or out of range.
  static std::optional<Time> from_units(double units);

  [[nodiscard]] constexpr std::int64_t ticks() const { return t_; }
  [[nodiscard]] constexpr bool finite() const { return t_ != infinity().t_; }
  [[nodiscard]] double units() const { return static_cast<double>(t_) / kTicksPerUnit; }
  // The exact decimal: "27.4", "3", "0.000000001", "inf".
  [[nodiscard]] std::string text() const;

  // Saturating: a sum past the largest time is infinity (callers that must not overflow check
  // `checked_add`).
  friend constexpr Time operator+(Time a, Time b) {
    std::int64_t r;
    if (!a.finite() || !b.finite() || __builtin_add_overflow(a.t_, b.t_, &r) || r > kMaxTicks) return infinity();
    return Time(r);
  }
  friend constexpr Time operator-(Time a, Time b) { return Time(a.t_ - b.t_); }
  Time& operator+=(Time b) { return *this = *this + b; }
  static constexpr std::optional<Time> checked_add(Time a, Time b) {
    Time r = a + b;
    if (!r.finite()) return std::nullopt;
    return r;
  }
  // The least time t with t * n >= *this: a makespan is a whole number of ticks, so a lower
  // bound on it may round up.
  [[nodiscard]] constexpr Time div_ceil(std::int64_t n) const {
    return finite() ? Time(t_ / n + (t_ % n > 0 ? 1 : 0)) : *this;
  }
  friend constexpr auto operator<=>(Time, Time) = default;

 private:
  constexpr explicit Time(std::int64_t t) : t_(t) {}
  std::int64_t t_ = 0;
};

}  // namespace fas
