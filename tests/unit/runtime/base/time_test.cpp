#include <doctest/doctest.h>

#include <limits>

#include "fas/time.h"

using fas::Time;

TEST_CASE("a time rounds a duration to the nearest tick once, and sums of decimals are exact") {
  Time t = *Time::from_units(1.4);
  CHECK(t.ticks() == 1'400'000'000);
  CHECK(t + t + t == *Time::from_units(4.2));  // 1.4 + 1.4 + 1.4 != 4.2 in doubles
  CHECK(1.4 + 1.4 + 1.4 != 4.2);
  CHECK(Time::from_units(0.1 + 0.2) == Time::from_units(0.3));
  CHECK(Time::from_units(2.5e-10)->ticks() == 0);
  CHECK(Time::from_units(7.5e-10)->ticks() == 1);
}

TEST_CASE("a time prints as its exact decimal") {
  CHECK(Time().text() == "0");
  CHECK(Time::from_units(27.4)->text() == "27.4");
  CHECK(Time::from_units(3)->text() == "3");
  CHECK(Time::ticks(1).text() == "0.000000001");
  CHECK(Time::ticks(-1'500'000'000).text() == "-1.5");
  CHECK(Time::ticks(-500'000'000).text() == "-0.5");
  CHECK(Time::infinity().text() == "inf");
}

TEST_CASE("what is not a time is refused, sums past the largest time are infinite") {
  CHECK_FALSE(Time::from_units(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(Time::from_units(std::numeric_limits<double>::infinity()));
  CHECK_FALSE(Time::from_units(1e10));
  CHECK(Time::from_units(9e9));
  Time big = *Time::from_units(9e9);
  CHECK_FALSE((big + big).finite());
  CHECK_FALSE(Time::checked_add(big, big));
  CHECK(Time::checked_add(big, Time::ticks(1)) == Time::ticks(big.ticks() + 1));
  CHECK((Time::infinity() + Time::ticks(-5)) == Time::infinity());
}

TEST_CASE("div_ceil rounds a lower bound up to a whole tick") {
  CHECK(Time::ticks(10).div_ceil(3) == Time::ticks(4));
  CHECK(Time::ticks(9).div_ceil(3) == Time::ticks(3));
  CHECK(Time().div_ceil(2) == Time());
  CHECK(Time::infinity().div_ceil(2) == Time::infinity());
}
