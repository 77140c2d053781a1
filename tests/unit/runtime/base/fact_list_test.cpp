// FactList (detail/fact_list.h): facts in one array, each read back as it was pushed.
#include <doctest/doctest.h>

#include <vector>

#include "detail/fact_list.h"

using namespace fas;

TEST_CASE("a fact list gives back each fact, in order, empty ones too") {
  std::vector<std::vector<Value>> facts = {
      {Value::symbol(SymbolId(3)), Value::integer(1), Value::decimal(2.5)},
      {},
      {Value::string(SymbolId(7))},
      {Value::integer(-4), Value::integer(5)},
  };
  FactList list(facts);
  REQUIRE(list.size() == facts.size());
  CHECK_FALSE(list.empty());
  CHECK(list.values() == 6);
  for (std::size_t i = 0; i < facts.size(); ++i) {
    CAPTURE(i);
    std::span<const Value> f = list[i];
    CHECK(std::vector<Value>(f.begin(), f.end()) == facts[i]);
  }
  std::size_t i = 0;
  for (std::span<const Value> f : list) CHECK(std::vector<Value>(f.begin(), f.end()) == facts[i++]);
  CHECK(i == facts.size());

  FactList same;
  same.reserve(4, 6);
  for (const auto& f : facts) same.push_back(f);
  CHECK(same == list);
  same.push_back({Value::integer(9)});
  CHECK_FALSE(same == list);
  CHECK(same[4].size() == 1);
  CHECK(same[4][0] == Value::integer(9));
  CHECK(FactList().empty());
  CHECK(FactList().begin() == FactList().end());
}
