// Draws from seed 000's delay distributions (Definition 3) with a generator whose output the
// C++ standard fixes (mt19937_64) and inverse transforms written here, so that a seed gives the
// same durations on every platform (std::*_distribution may differ between libraries).
#pragma once

#include <cstdint>
#include <random>

#include "detail/distribution.h"

namespace fas::sim {

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : gen_(seed) {}
  // In [0, 1).
  double uniform01() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  // A draw of `d`, never negative (a gauss is cut at 0).
  double draw(const Distribution& d);
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : gen_() % n; }

 private:
  std::mt19937_64 gen_;
};

}  // namespace fas::sim
