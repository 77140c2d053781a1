// The join index against a plain model: items come and go under their keys (colliding keys
// included, so probe runs wrap), an emptied key finds nothing at once (its slot kept vacant
// until a rebuild), and memory follows the live keys.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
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

TEST_CASE("items come and go under their key; an emptied key is gone") {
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
  CHECK(ix.keys() == 1);
  ix.add(7, 5);
  CHECK(items(ix, 7) == std::vector<std::uint32_t>{5});
  CHECK(ix.keys() == 2);
  CHECK(items(ix, 9) == std::vector<std::uint32_t>{4});
}

// (Here the ever-new keys mostly keep an item, so the live keys grow to 18,000: the array's size
// follows them whether or not the vacant keys go. The next case checks that those go.)
TEST_CASE("random adds and erases agree with a model, on colliding keys and on ever-new ones") {
  std::mt19937 rng(6);
  JoinIndex ix;
  std::map<std::uint64_t, std::vector<std::uint32_t>> model;
  for (int step = 0; step < 60000; ++step) {
    // Few keys at first (long probe runs in a small array), then ever-new ones.
    std::uint64_t key = step < 30000 ? rng() % 300 : 1000 + static_cast<std::uint64_t>(step) + rng() % 50;
    std::uint32_t item = rng() % 4;
    auto& want = model[key];
    bool has = std::find(want.begin(), want.end(), item) != want.end();
    if (has && rng() % 2) {
      ix.erase(key, item);
      want.erase(std::find(want.begin(), want.end(), item));
    } else if (!has) {
      ix.add(key, item);
      want.push_back(item);
    }
    if (want.empty()) model.erase(key);
    if (step % 97 == 0 || step > 59900) {
      for (auto& [k, v] : model) {
        std::vector<std::uint32_t> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        REQUIRE(items(ix, k) == sorted);
      }
      REQUIRE(ix.keys() == model.size());
    }
  }
  // Everything erased: nothing left.
  for (auto& [k, v] : model)
    for (std::uint32_t i : v) ix.erase(k, i);
  CHECK(ix.keys() == 0);
  for (std::uint64_t k = 0; k < 2000; ++k) CHECK(ix.find(k) == nullptr);
}

TEST_CASE("a key that empties and comes back keeps its slot; a rebuild drops the vacant keys") {
  JoinIndex ix;
  for (std::uint32_t k = 0; k < 10; ++k) ix.add(k, k);
  const JoinIndex::Bucket* b = ix.find(3);
  REQUIRE(b != nullptr);
  ix.erase(3, 3);
  CHECK(ix.find(3) == nullptr);
  CHECK(ix.keys() == 9);
  ix.add(3, 30);
  CHECK(ix.find(3) == b);  // the same slot, not a new one
  CHECK(items(ix, 3) == std::vector<std::uint32_t>{30});
  // Keys going for good: their slots are vacant until the adds to come rebuild the array,
  // which shrinks to what the live keys need.
  JoinIndex big;
  for (std::uint32_t k = 0; k < 5000; ++k) big.add(k, k);
  std::size_t full = big.capacity();
  for (std::uint32_t k = 0; k < 5000; ++k) big.erase(k, k);
  CHECK(big.keys() == 0);
  CHECK(big.capacity() == full);
  for (std::uint32_t k = 10000; k < 10000 + 10000; ++k) {
    big.add(k, k);
    big.erase(k, k);
  }
  CHECK(big.capacity() == 16);
  JoinIndex kept(false);  // an index that does not shrink
  for (std::uint32_t k = 0; k < 5000; ++k) kept.add(k, k);
  for (std::uint32_t k = 0; k < 5000; ++k) kept.erase(k, k);
  for (std::uint32_t k = 10000; k < 10000 + 10000; ++k) {
    kept.add(k, k);
    kept.erase(k, k);
  }
  CHECK(kept.capacity() == full);
}
