// Trans (Reinefeld and Marsland 1994): a direct-mapped table in which each entry remembers that a
// state was searched with a slack (bound - g) without reaching the goal, and the least f beyond
// the bound met below it. Replacement: always (the newest search is the one most likely to meet
// the state again). Times are exact, so a slack compares without rounding.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "detail/search.h"
#include "fas/time.h"

namespace fas::search {

class TranspositionTable {
 public:
  // The largest power-of-two table of at most `mb` MiB (none for 0). The caller checks that `mb`
  // is at most kMaxTranspositionMb; allocation failure throws std::bad_alloc.
  explicit TranspositionTable(std::size_t mb) {
    if (mb == 0) return;
    std::size_t bytes = std::min(mb, kMaxTranspositionMb) << 20;
    entries_.assign(std::bit_floor(bytes / sizeof(Entry)), Entry{});
  }
  // The entry of the state with hash `key` and second hash `check`; a key that matches with
  // another check is a hash collision (counted in `collisions`), never a hit.
  [[nodiscard]] const Time* lookup(std::uint64_t key, std::uint64_t check, Time slack, std::uint64_t& collisions) const {
    if (entries_.empty()) return nullptr;
    const Entry& e = entries_[key & (entries_.size() - 1)];
    if (!e.used || e.key != key) return nullptr;
    if (e.check != check) {
      ++collisions;
      return nullptr;
    }
    return e.slack >= slack ? &e.next_f : nullptr;
  }
  void store(std::uint64_t key, std::uint64_t check, Time slack, Time next_f) {
    if (!entries_.empty()) entries_[key & (entries_.size() - 1)] = Entry{key, check, slack, next_f, true};
  }

 private:
  struct Entry {
    std::uint64_t key = 0, check = 0;
    Time slack, next_f;
    bool used = false;
  };
  std::vector<Entry> entries_;
};

}  // namespace fas::search
