// The transposition table (search/transposition_table.h) and the memory under it
// (search/table_memory.h): a table of 2 MiB or more is mapped on its own, from a huge page's
// boundary, a smaller one comes from malloc; both start as zeros, which is every entry empty.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <utility>

#include "search/table_memory.h"
#include "search/transposition_table.h"

using namespace fas;
using namespace fas::search;

namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

bool all_zero(const TableMemory& m) {
  const auto* p = static_cast<const unsigned char*>(m.data());
  for (std::size_t i = 0; i < m.size(); i += 4093)
    if (p[i] != 0) return false;
  return p[m.size() - 1] == 0;
}

}  // namespace

TEST_CASE("table memory: zeros of the size asked for, a large table from a huge page's boundary") {
  for (std::size_t bytes : {std::size_t{4096}, std::size_t{1} << 20, kHuge, std::size_t{8} << 20, (std::size_t{8} << 20) + 4096}) {
    CAPTURE(bytes);
    TableMemory m(bytes);
    REQUIRE(m.data() != nullptr);
    CHECK(m.size() == bytes);
    CHECK(all_zero(m));
    if (bytes >= kHuge) CHECK(reinterpret_cast<std::uintptr_t>(m.data()) % kHuge == 0);
    std::memset(m.data(), 0xAB, bytes);  // all of it is the table's to write
    CHECK(static_cast<unsigned char*>(m.data())[bytes - 1] == 0xAB);
  }
  TableMemory none(0);
  CHECK(none.data() == nullptr);
  CHECK(none.size() == 0);
}

TEST_CASE("table memory: a move hands the memory over, and an assignment frees what it had") {
  TableMemory a(std::size_t{4} << 20), small(4096);
  void* p = a.data();
  TableMemory b(std::move(a));
  CHECK(b.data() == p);
  CHECK(a.data() == nullptr);  // NOLINT(bugprone-use-after-move): a moved-from table is empty
  CHECK(a.size() == 0);
  b = std::move(small);
  CHECK(b.size() == 4096);
  CHECK(all_zero(b));
}

TEST_CASE("transposition table: what was stored is found with the slack it was searched with, on either kind of memory") {
  for (std::size_t mb : {std::size_t{1}, std::size_t{4}}) {
    CAPTURE(mb);
    TranspositionTable tt(mb);
    std::uint64_t collisions = 0;
    CHECK_FALSE(tt.lookup(12345, 678, Time::ticks(0), collisions));  // empty
    tt.store(12345, 678, Time::ticks(10), Time::ticks(42));
    auto hit = tt.lookup(12345, 678, Time::ticks(10), collisions);
    REQUIRE(hit);
    CHECK(*hit == Time::ticks(42));
    CHECK(tt.lookup(12345, 678, Time::ticks(5), collisions));        // searched deeper than asked
    CHECK_FALSE(tt.lookup(12345, 678, Time::ticks(11), collisions));  // not as deep
    CHECK(collisions == 0);
    CHECK_FALSE(tt.lookup(12345, 679, Time::ticks(0), collisions));  // the same slot, another state
    CHECK(collisions == 1);
    // Keys that share the slot's low bits replace it (always-replace); the last entry of the
    // table is as usable as the first.
    std::uint64_t last = (std::uint64_t{mb} << 20) / 32 - 1;
    tt.store(last, 9, Time::ticks(1), Time::ticks(2));
    CHECK(tt.lookup(last, 9, Time::ticks(1), collisions) == Time::ticks(2));
  }
  TranspositionTable none(0);
  std::uint64_t collisions = 0;
  none.store(1, 2, Time::ticks(0), Time::ticks(0));
  CHECK_FALSE(none.lookup(1, 2, Time::ticks(0), collisions));
}
