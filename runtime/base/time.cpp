#include "fas/time.h"

#include <cmath>

namespace fas {

std::optional<Time> Time::from_units(double units) {
  if (!std::isfinite(units)) return std::nullopt;
  double t = std::round(units * static_cast<double>(kTicksPerUnit));
  // Both bounds are exact doubles (2^63 and -2^63); beyond them the cast is undefined.
  if (t >= 9223372036854775808.0 || t < -9223372036854775808.0) return std::nullopt;
  auto ticks = static_cast<std::int64_t>(t);
  if (ticks > kMaxTicks) return std::nullopt;
  return Time(ticks);
}

std::string Time::text() const {
  if (!finite()) return "inf";
  std::int64_t whole = t_ / kTicksPerUnit, frac = t_ % kTicksPerUnit;
  std::string s = (t_ < 0 && whole == 0 ? "-" : "") + std::to_string(whole);
  if (frac == 0) return s;
  std::string digits = std::to_string(frac < 0 ? -frac : frac);
  digits.insert(0, 9 - digits.size(), '0');
  while (digits.back() == '0') digits.pop_back();
  return s + "." + digits;
}

}  // namespace fas
