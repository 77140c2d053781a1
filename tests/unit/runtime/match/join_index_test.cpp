// The join index against a plain model: items come and go under their keys (colliding keys
// included, so probe runs wrap and shift back), an emptied key is gone at once, and memory
// follows the live keys.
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

TEST_CASE("random adds and erases agree with a model, and keys that never come back do not pile up") {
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
