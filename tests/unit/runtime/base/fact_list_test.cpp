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

TEST_CASE("a firing's facts written in place read back as written, the list reused after clear, and kept as vectors") {
  FactList t;
  CHECK(t.empty());
  auto a = t.add(2);
  a[0] = Value::integer(1);
  a[1] = Value::integer(2);
  std::vector<Value> b{Value::integer(3)};
  t.push_back(b);
  t.add(0);  // a fact of no fields is one fact still
  REQUIRE(t.size() == 3);
  CHECK(t[0].size() == 2);
  CHECK(t[0][1] == Value::integer(2));
  CHECK(t[1][0] == Value::integer(3));
  CHECK(t[2].empty());
  std::vector<std::vector<Value>> kept = t.vectors();
  CHECK(kept == std::vector<std::vector<Value>>{{Value::integer(1), Value::integer(2)}, {Value::integer(3)}, {}});
  CHECK(t == kept);
  std::size_t n = 0;
  for (std::span<const Value> fact : t) n += fact.size();
  CHECK(n == 3);
  FactList same;
  same.push_back(kept[0]);
  same.push_back(kept[1]);
  CHECK_FALSE(same == t);  // two facts are not three
  same.add(0);
  CHECK(same == t);
  // The same values cut differently are other facts.
  FactList cut;
  cut.push_back(std::vector<Value>{Value::integer(1)});
  cut.push_back(std::vector<Value>{Value::integer(2), Value::integer(3)});
  cut.add(0);
  CHECK_FALSE(cut == t);
  CHECK_FALSE(cut == kept);
  t.clear();
  CHECK(t.empty());
  CHECK(t.vectors().empty());
  t.push_back(b);
  CHECK(t.size() == 1);
  CHECK(t[0][0] == Value::integer(3));
}
