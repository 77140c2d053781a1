// Trans (Reinefeld and Marsland 1994): a direct-mapped table in which each entry remembers that a
// state was searched with a slack (bound - g) without reaching the goal, and the least f beyond
// the bound met below it. Replacement: always (the newest search is the one most likely to meet
// the state again). Times are exact, so a slack compares without rounding.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "fas/search.h"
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
  [[nodiscard]] const Time* lookup(std::uint64_t key, Time slack) const {
    if (entries_.empty()) return nullptr;
    const Entry& e = entries_[key & (entries_.size() - 1)];
    return e.used && e.key == key && e.slack >= slack ? &e.next_f : nullptr;
  }
  void store(std::uint64_t key, Time slack, Time next_f) {
    if (!entries_.empty()) entries_[key & (entries_.size() - 1)] = Entry{key, slack, next_f, true};
  }

 private:
  struct Entry {
    std::uint64_t key = 0;
    Time slack, next_f;
    bool used = false;
  };
  std::vector<Entry> entries_;
};

}  // namespace fas::search
