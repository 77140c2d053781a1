// Trans (Reinefeld and Marsland 1994): a direct-mapped table in which each entry remembers that a
// state was searched with a slack (bound - g) without reaching the goal, and the least f beyond
// the bound met below it. Replacement: always (the newest search is the one most likely to meet
// the state again). Times are exact, so a slack compares without rounding.
//
// The threads of a parallel search share one table without a lock (Hyatt and Mann's lockless
// hashing): an entry is four words, each read and written on its own (relaxed atomics), the first
// holding the key xor the other three. An entry torn by two threads writing at once (words of
// both) fails that check on reading and is a miss, so a reader sees only what one store wrote.
//
// The table's memory (table_memory.h) is the system's zero pages, mapped only as they are first
// touched, so a search (one a simulator's decision makes) pays for the entries it uses, not for
// clearing 64 MiB up front (a memset that was 6.5% of a 30,000-node search); from 2 MiB on it is
// a mapping of its own on transparent huge pages where the kernel has them, so that a lookup, a
// random access over the whole table, does not miss the TLB as well as the cache.
// Entries are plain words, read and written through std::atomic_ref.
#pragma once

#include <atomic>
#include <bit>
#include <cstdint>
#include <optional>

#include "detail/search.h"
#include "fas/time.h"
#include "search/table_memory.h"

namespace fas::search {

class TranspositionTable {
 public:
  // The largest power-of-two table of at most `mb` MiB (none for 0). The caller checks that `mb`
  // is at most kMaxTranspositionMb; allocation failure throws std::bad_alloc.
  explicit TranspositionTable(std::size_t mb) {
    if (mb == 0) return;
    std::size_t bytes = std::min(mb, kMaxTranspositionMb) << 20;
    size_ = std::bit_floor(bytes / sizeof(Entry));
    memory_ = TableMemory(size_ * sizeof(Entry));  // every word 0: no entry
    entries_ = static_cast<Entry*>(memory_.data());
  }
  // The entry of the state with hash `key` and second hash `check`: its least f beyond, when it
  // was searched with at least `slack`. A key that matches with another check is a hash
  // collision (counted in `collisions`), never a hit.
  [[nodiscard]] std::optional<Time> lookup(std::uint64_t key, std::uint64_t check, Time slack, std::uint64_t& collisions) const {
    if (!size_ || check == 0) return std::nullopt;
    Entry& e = entries_[key & (size_ - 1)];
    std::uint64_t w0 = word(e, 0).load(std::memory_order_relaxed), c = word(e, 1).load(std::memory_order_relaxed),
                  s = word(e, 2).load(std::memory_order_relaxed), n = word(e, 3).load(std::memory_order_relaxed);
    if (c == 0 || (w0 ^ c ^ s ^ n) != key) return std::nullopt;  // empty, another state, or torn
    if (c != check) {
      ++collisions;
      return std::nullopt;
    }
    if (Time::ticks(static_cast<std::int64_t>(s)) < slack) return std::nullopt;
    return Time::ticks(static_cast<std::int64_t>(n));
  }
  // A check of 0 marks an empty entry: that state (one in 2^64) is not stored.
  void store(std::uint64_t key, std::uint64_t check, Time slack, Time next_f) {
    if (!size_ || check == 0) return;
    Entry& e = entries_[key & (size_ - 1)];
    auto s = static_cast<std::uint64_t>(slack.ticks()), n = static_cast<std::uint64_t>(next_f.ticks());
    word(e, 0).store(key ^ check ^ s ^ n, std::memory_order_relaxed);
    word(e, 1).store(check, std::memory_order_relaxed);
    word(e, 2).store(s, std::memory_order_relaxed);
    word(e, 3).store(n, std::memory_order_relaxed);
  }

 private:
  struct Entry {
    std::uint64_t w[4];  // key ^ check ^ slack ^ next_f, check, slack, next_f
  };
  static std::atomic_ref<std::uint64_t> word(Entry& e, int i) { return std::atomic_ref<std::uint64_t>(e.w[i]); }
  TableMemory memory_;
  Entry* entries_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace fas::search
