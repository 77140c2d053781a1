#include <doctest/doctest.h>

#include "engine/tuples.h"

using namespace fas;

TEST_CASE("a firing's tuples read back as they were written, reused after clear, and kept as vectors") {
  Tuples t;
  CHECK(t.empty());
  auto a = t.add(2);
  a[0] = Value::integer(1);
  a[1] = Value::integer(2);
  std::vector<Value> b{Value::integer(3)};
  t.push_back(b);
  t.add(0);  // a tuple of no fields is one tuple still
  REQUIRE(t.size() == 3);
  CHECK(t[0].size() == 2);
  CHECK(t[0][1] == Value::integer(2));
  CHECK(t[1][0] == Value::integer(3));
  CHECK(t[2].empty());
  std::vector<std::vector<Value>> kept = t;
  CHECK(kept == std::vector<std::vector<Value>>{{Value::integer(1), Value::integer(2)}, {Value::integer(3)}, {}});
  CHECK(t == kept);
  std::size_t n = 0;
  for (std::span<const Value> tuple : t) n += tuple.size();
  CHECK(n == 3);
  Tuples same;
  same.push_back(kept[0]);
  same.push_back(kept[1]);
  CHECK_FALSE(same == t);  // two tuples are not three
  same.add(0);
  CHECK(same == t);
  // The same values cut differently are other tuples.
  Tuples cut;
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
