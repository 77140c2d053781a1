// A join node's hash index: the tokens (left) or facts (right) under each join key. Open
// addressing with linear probing in one array, so a probe costs one cache line, not a walk
// through linked nodes; a new key allocates nothing (a bucket holds two items inline). A key
// whose bucket empties is removed at once by shifting its probe run back (no tombstones, no
// sweeps), so memory follows the live keys even when keys never come back (ever-new seat
// numbers, ids); the array keeps the size its most keys needed (a search's keys rise and fall
// with its depth: shrinking would rebuild over and over). Pointers to buckets stay valid until
// the next add or erase of this index.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <boost/container/small_vector.hpp>

namespace fas {

class JoinIndex {
 public:
  using Bucket = boost::container::small_vector<std::uint32_t, 2>;

  void add(std::uint64_t key, std::uint32_t item) {
    if (2 * (used_ + 1) > slots_.size()) rebuild(std::max<std::size_t>(16, 2 * slots_.size()));
    Slot& s = slots_[probe(key)];
    if (!s.used) {
      s.used = true;
      s.key = key;
      ++used_;
    }
    s.items.push_back(item);
  }

  void erase(std::uint64_t key, std::uint32_t item) {
    if (slots_.empty()) return;
    std::size_t i = probe(key);
    Slot& s = slots_[i];
    if (!s.used) return;
    Bucket& b = s.items;
    // From the back: what goes first is most often what came last (a search undoes its
    // firings in reverse), and a large bucket is then not scanned whole.
    auto pos = std::find(b.rbegin(), b.rend(), item);
    if (pos == b.rend()) return;
    *pos = b.back();
    b.pop_back();
    if (b.empty()) remove_slot(i);
  }

  // Keys held (memory accounting, tests).
  [[nodiscard]] std::size_t keys() const { return used_; }

  // The items under `key`, or nullptr.
  [[nodiscard]] const Bucket* find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    const Slot& s = slots_[probe(key)];
    return s.used ? &s.items : nullptr;
  }

 private:
  struct Slot {
    std::uint64_t key = 0;
    bool used = false;
    Bucket items;
  };

  [[nodiscard]] std::size_t home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (slots_.size() - 1);
  }

  // The slot of `key`, or the free slot where it would go.
  [[nodiscard]] std::size_t probe(std::uint64_t key) const {
    std::size_t mask = slots_.size() - 1;
    std::size_t i = home(key);
    while (slots_[i].used && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }

  // Frees slot i: each later key of its probe run whose home is not between i and it moves
  // back into the hole, so every key stays reachable from its home without gaps.
  void remove_slot(std::size_t i) {
    std::size_t mask = slots_.size() - 1;
    for (std::size_t j = (i + 1) & mask; slots_[j].used; j = (j + 1) & mask) {
      std::size_t k = home(slots_[j].key);
      bool stays = i <= j ? (i < k && k <= j) : (i < k || k <= j);
      if (stays) continue;
      slots_[i].key = slots_[j].key;
      slots_[i].items = std::move(slots_[j].items);
      i = j;
    }
    slots_[i].used = false;
    slots_[i].items.clear();
    --used_;
  }

  // A new array of `size` slots (a power of two) with every bucket: growing.
  void rebuild(std::size_t size) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(size, Slot{});
    used_ = 0;
    for (Slot& s : old) {
      if (!s.used) continue;
      Slot& d = slots_[probe(s.key)];
      d.used = true;
      d.key = s.key;
      d.items = std::move(s.items);
      ++used_;
    }
  }

  std::vector<Slot> slots_;  // a power of two in size, at most half used
  std::size_t used_ = 0;     // slots holding a key (each with a non-empty bucket)
};

}  // namespace fas
