#include "detail/distribution.h"

#include <array>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "detail/value.h"

namespace fas {

namespace {
struct Entry {
  std::string_view name;
  DistributionKind kind;
  int arity;
};
constexpr std::array kEntries = {
    Entry{"uniform", DistributionKind::Uniform, 2},
    Entry{"gauss", DistributionKind::Gauss, 2},
    Entry{"triangular", DistributionKind::Triangular, 3},
    Entry{"exponential", DistributionKind::Exponential, 1},
};
}  // namespace

std::optional<DistributionSignature> find_distribution(std::string_view name) {
  for (const auto& e : kEntries)
    if (e.name == name) return DistributionSignature{e.kind, e.arity};
  return std::nullopt;
}

std::string_view distribution_name(DistributionKind kind) {
  for (const auto& e : kEntries)
    if (e.kind == kind) return e.name;
  return "constant";
}

double Distribution::mean() const {
  switch (kind) {
    case DistributionKind::Constant: return a;
    case DistributionKind::Uniform: return (a + b) / 2;
    case DistributionKind::Gauss: return a;
    case DistributionKind::Triangular: return (a + b + c) / 3;
    case DistributionKind::Exponential: return a;
  }
  return a;
}

std::optional<std::string> Distribution::invalid_reason() const {
  auto bad = [](double x) { return !std::isfinite(x); };
  if (bad(a) || bad(b) || bad(c)) return std::string("a parameter is not a finite number");
  switch (kind) {
    case DistributionKind::Constant:
      if (a < 0) return fmt::format("a duration cannot be negative ({})", format_decimal(a));
      break;
    case DistributionKind::Uniform:
      if (a < 0) return std::string("uniform(A, B) needs A >= 0: a duration cannot be negative");
      if (a > b) return std::string("uniform(A, B) needs A <= B");
      break;
    case DistributionKind::Gauss:
      // Samples are cut at zero by the simulator; the plan value must still be a duration.
      if (a < 0) return std::string("gauss(MEAN, SD) needs MEAN >= 0: a duration cannot be negative");
      if (b < 0) return std::string("gauss(MEAN, SD) needs SD >= 0");
      break;
    case DistributionKind::Triangular:
      if (a < 0) return std::string("triangular(MIN, MODE, MAX) needs MIN >= 0: a duration cannot be negative");
      if (!(a <= b && b <= c)) return std::string("triangular(MIN, MODE, MAX) needs MIN <= MODE <= MAX");
      break;
    case DistributionKind::Exponential:
      if (a <= 0) return std::string("exponential(MEAN) needs MEAN > 0");
      break;
  }
  return std::nullopt;
}

std::string Distribution::to_string() const {
  auto n = [](double x) {
    double i;
    return std::modf(x, &i) == 0 && std::fabs(x) < 1e15 ? fmt::format("{}", static_cast<long long>(x))
                                                         : format_decimal(x);
  };
  switch (kind) {
    case DistributionKind::Constant: return n(a);
    case DistributionKind::Uniform: return fmt::format("uniform({}, {})", n(a), n(b));
    case DistributionKind::Gauss: return fmt::format("gauss({}, {})", n(a), n(b));
    case DistributionKind::Triangular: return fmt::format("triangular({}, {}, {})", n(a), n(b), n(c));
    case DistributionKind::Exponential: return fmt::format("exponential({})", n(a));
  }
  return {};
}

}  // namespace fas
