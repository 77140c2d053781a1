#include "sim/sample.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fas::sim {

double Sampler::draw(const Distribution& d) {
  switch (d.kind) {
    case DistributionKind::Constant: return d.a;
    case DistributionKind::Uniform: return d.a + (d.b - d.a) * uniform01();
    case DistributionKind::Gauss: {
      // Box-Muller; 1 - u keeps the logarithm's argument in (0, 1].
      double u = 1 - uniform01(), v = uniform01();
      double z = std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
      return std::max(0.0, d.a + d.b * z);
    }
    case DistributionKind::Triangular: {
      double lo = d.a, mode = d.b, hi = d.c, u = uniform01();
      if (hi <= lo) return lo;
      double cut = (mode - lo) / (hi - lo);
      return u < cut ? lo + std::sqrt(u * (hi - lo) * (mode - lo)) : hi - std::sqrt((1 - u) * (hi - lo) * (hi - mode));
    }
    case DistributionKind::Exponential: return -d.a * std::log(1 - uniform01());
  }
  return d.a;
}

}  // namespace fas::sim
