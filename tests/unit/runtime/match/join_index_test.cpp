// The join index keeps an emptied bucket for the next item under its key, and sweeps emptied
// buckets once they outnumber the live ones, so memory follows the live keys.
#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "match/join_index.h"

using fas::JoinIndex;

namespace {
std::vector<std::uint32_t> items(const JoinIndex& ix, std::uint64_t key) {
  const JoinIndex::Bucket* b = ix.find(key);
  if (!b) return {};
  std::vector<std::uint32_t> v(b->begin(), b->end());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

TEST_CASE("items come and go under their key; an emptied bucket is found as nothing, and kept") {
  JoinIndex ix;
  ix.add(7, 1);
  ix.add(7, 2);
  ix.add(7, 3);
  ix.add(9, 4);
  CHECK(items(ix, 7) == std::vector<std::uint32_t>{1, 2, 3});
  ix.erase(7, 2);
  ix.erase(7, 99);  // not there: nothing changes
  ix.erase(8, 1);   // no such key
  CHECK(items(ix, 7) == std::vector<std::uint32_t>{1, 3});
  ix.erase(7, 1);
  ix.erase(7, 3);
  CHECK(ix.find(7) == nullptr);
  CHECK(ix.keys() == 2);  // kept for the next item under 7
  ix.add(7, 5);
  CHECK(items(ix, 7) == std::vector<std::uint32_t>{5});
  CHECK(ix.keys() == 2);
  CHECK(items(ix, 9) == std::vector<std::uint32_t>{4});
}

TEST_CASE("emptied buckets are swept once they outnumber the live ones, the live ones kept") {
  JoinIndex ix;
  for (std::uint64_t k = 0; k < 100; ++k) ix.add(k, static_cast<std::uint32_t>(k));  // live
  for (std::uint64_t k = 1000; k < 21000; ++k) {  // 20,000 keys that come once and go
    ix.add(k, 1);
    ix.erase(k, 1);
  }
  CHECK(ix.keys() < 100 + 1100);  // never more than a thousand and a bit emptied ones
  for (std::uint64_t k = 0; k < 100; ++k) CHECK(items(ix, k) == std::vector<std::uint32_t>{static_cast<std::uint32_t>(k)});
  for (std::uint64_t k = 1000; k < 21000; k += 997) CHECK(ix.find(k) == nullptr);
  // A bucket emptied and used again is not counted as empty twice: the sweep still holds.
  for (int round = 0; round < 3; ++round)
    for (std::uint64_t k = 0; k < 100; ++k) {
      ix.erase(k, static_cast<std::uint32_t>(k));
      ix.add(k, static_cast<std::uint32_t>(k));
    }
  for (std::uint64_t k = 30000; k < 33000; ++k) {
    ix.add(k, 1);
    ix.erase(k, 1);
  }
  CHECK(ix.keys() < 100 + 1100);
  for (std::uint64_t k = 0; k < 100; ++k) CHECK(ix.find(k) != nullptr);
}
