#include <doctest/doctest.h>

#include "detail/distribution.h"

using namespace fas;

TEST_CASE("the plan value of a distribution is its mean") {
  CHECK(Distribution::constant(4).mean() == 4);
  CHECK(Distribution{DistributionKind::Uniform, 2, 4, 0}.mean() == 3);
  CHECK(Distribution{DistributionKind::Gauss, 5, 1, 0}.mean() == 5);
  CHECK(Distribution{DistributionKind::Triangular, 1, 2, 6, }.mean() == 3);
  CHECK(Distribution{DistributionKind::Exponential, 7, 0, 0}.mean() == 7);
}

TEST_CASE("parameters that make no duration are refused with a reason") {
  CHECK(Distribution::constant(-1).invalid_reason());
  CHECK(Distribution{DistributionKind::Uniform, 3, 2, 0}.invalid_reason());
  CHECK(Distribution{DistributionKind::Uniform, -1, 2, 0}.invalid_reason());
  CHECK(Distribution{DistributionKind::Gauss, 3, -1, 0}.invalid_reason());
  CHECK(Distribution{DistributionKind::Triangular, 1, 5, 4}.invalid_reason());
  CHECK(Distribution{DistributionKind::Exponential, 0, 0, 0}.invalid_reason());
  CHECK_FALSE(Distribution{DistributionKind::Triangular, 1, 1, 4}.invalid_reason());
  CHECK_FALSE(Distribution::constant(0).invalid_reason());
}

TEST_CASE("distributions are found by name with their arity") {
  auto u = find_distribution("uniform");
  REQUIRE(u);
  CHECK(u->arity == 2);
  CHECK(find_distribution("triangular")->arity == 3);
  CHECK_FALSE(find_distribution("normal"));
  CHECK(Distribution{DistributionKind::Triangular, 1, 2.5, 4}.to_string() == "triangular(1, 2.5, 4)");
}
