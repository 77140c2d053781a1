// The node pool (detail/node_pool.h): every node handed out is distinct and aligned, a freed node
// is handed out again before any new one, nodes of another size come from the heap, and a std::set
// over it keeps its elements across many blocks.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <unordered_set>
#include <vector>

#include "detail/node_pool.h"

using namespace fas;

TEST_CASE("node pool: distinct aligned nodes across blocks, freed ones first again") {
  NodePool pool;
  constexpr std::size_t kSize = 40, kCount = 20000;  // many blocks: 64, 128, 256, ... nodes
  std::vector<void*> nodes;
  std::unordered_set<void*> seen;
  for (std::size_t i = 0; i < kCount; ++i) {
    void* p = pool.allocate(kSize);
    CHECK(reinterpret_cast<std::uintptr_t>(p) % alignof(std::max_align_t) == 0);
    CHECK(seen.insert(p).second);
    std::memset(p, static_cast<int>(i & 0xFF), kSize);  // each node's bytes are its own
    nodes.push_back(p);
  }
  for (std::size_t i = 0; i < kCount; ++i) CHECK(static_cast<unsigned char*>(nodes[i])[kSize - 1] == (i & 0xFF));
  // Freed nodes come back, newest freed first, before the current block's untouched ones.
  pool.deallocate(nodes[5], kSize);
  pool.deallocate(nodes[7], kSize);
  CHECK(pool.allocate(kSize) == nodes[7]);
  CHECK(pool.allocate(kSize) == nodes[5]);
  void* fresh = pool.allocate(kSize);
  CHECK(seen.count(fresh) == 0);
  // Another size is not the pool's: it comes from the heap and goes back there.
  void* other = pool.allocate(kSize * 2);
  CHECK(seen.count(other) == 0);
  pool.deallocate(other, kSize * 2);
}

TEST_CASE("node pool: a set over it holds what was put in, through inserts and erases") {
  NodePool pool;
  std::set<int, std::less<>, NodeAllocator<int>> s{std::less<>(), NodeAllocator<int>(&pool)};
  for (int i = 0; i < 50000; ++i) s.insert(i * 7 % 50000);
  CHECK(s.size() == 50000);
  for (int i = 0; i < 50000; i += 2) s.erase(i);
  for (int i = 0; i < 50000; i += 4) s.insert(i);
  CHECK(s.size() == 37500);
  int expect = 0;
  bool ordered = true;
  for (int v : s) {
    while (expect % 4 == 2) ++expect;
    ordered = ordered && v == expect;
    ++expect;
  }
  CHECK(ordered);
}
