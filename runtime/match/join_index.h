// A join node's hash index: the tokens (left) or facts (right) under each join key. Open
// addressing with linear probing in one array, so a probe costs one cache line, not a walk
// through linked nodes; a new key allocates nothing (a bucket holds two items inline). A key
// whose bucket empties is removed at once by shifting its probe run back (no tombstones, no
// sweeps), so memory follows the live keys even when keys never come back (ever-new seat
// numbers, ids); the array doubles at three quarters full and halves at an eighth. Pointers to
// buckets stay valid until the next add or erase of this index.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>


namespace fas {

// The items under one key: two inline, more in an array of their own. 16 bytes (a
// small_vector of the same inline size is 32), so an index slot is 24.
class JoinBucket {
 public:
  JoinBucket() = default;
  JoinBucket(const JoinBucket&) = delete;
  JoinBucket& operator=(const JoinBucket&) = delete;
  JoinBucket(JoinBucket&& o) noexcept : size_(o.size_), cap_(o.cap_), u_(o.u_) { o.size_ = 0, o.cap_ = kInline; }
  JoinBucket& operator=(JoinBucket&& o) noexcept {
    if (this != &o) {
      release();
      size_ = o.size_;
      cap_ = o.cap_;
      u_ = o.u_;
      o.size_ = 0;
      o.cap_ = kInline;
    }
    return *this;
  }
  ~JoinBucket() { release(); }

  [[nodiscard]] std::uint32_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] const std::uint32_t* begin() const { return data(); }
  [[nodiscard]] const std::uint32_t* end() const { return data() + size_; }
  [[nodiscard]] std::uint32_t operator[](std::size_t i) const { return data()[i]; }

  void push_back(std::uint32_t v) {
    if (size_ == cap_) grow();
    data()[size_++] = v;
  }
  // Removes the item at i, the last one taking its place.
  void swap_remove(std::uint32_t i) {
    std::uint32_t* d = data();
    d[i] = d[size_ - 1];
    --size_;
  }
  void clear() {
    release();
    size_ = 0;
    cap_ = kInline;
  }

 private:
  static constexpr std::uint32_t kInline = 2;
  [[nodiscard]] std::uint32_t* data() { return cap_ == kInline ? u_.items : u_.heap; }
  [[nodiscard]] const std::uint32_t* data() const { return cap_ == kInline ? u_.items : u_.heap; }
  void grow() {
    auto* bigger = new std::uint32_t[2 * cap_];
    std::copy(data(), data() + size_, bigger);
    release();
    u_.heap = bigger;
    cap_ *= 2;
  }
  void release() {
    if (cap_ != kInline) delete[] u_.heap;
  }
  std::uint32_t size_ = 0, cap_ = kInline;
  union Items {
    std::uint32_t items[kInline];
    std::uint32_t* heap;
  } u_{};
};

class JoinIndex {
 public:
  using Bucket = JoinBucket;

  JoinIndex() = default;
  // `shrinks` false: the array keeps its size when keys go (for an index whose keys all go and
  // come back again and again, where halving would rebuild it up and down each time).
  explicit JoinIndex(bool shrinks) : shrinks_(shrinks) {}

  void add(std::uint64_t key, std::uint32_t item) {
    if (4 * (used_ + 1) > 3 * slots_.size()) rebuild(std::max<std::size_t>(16, 2 * slots_.size()));
    Slot& s = slots_[probe(key)];
    if (s.items.empty()) {
      s.key = key;
      ++used_;
    }
    s.items.push_back(item);
  }

  void erase(std::uint64_t key, std::uint32_t item) {
    if (slots_.empty()) return;
    std::size_t i = probe(key);
    Bucket& b = slots_[i].items;
    // From the back: what goes first is most often what came last (a search undoes its
    // firings in reverse), and a large bucket is then not scanned whole.
    for (std::uint32_t k = b.size(); k-- > 0;) {
      if (b[k] != item) continue;
      b.swap_remove(k);
      if (b.empty()) remove_slot(i);
      return;
    }
  }

  // Keys held (memory accounting, tests).
  [[nodiscard]] std::size_t keys() const { return used_; }

  // The items under `key`, or nullptr.
  [[nodiscard]] const Bucket* find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    const Slot& s = slots_[probe(key)];
    return s.items.empty() ? nullptr : &s.items;
  }

 private:
  struct Slot {  // free when its bucket is empty
    std::uint64_t key = 0;
    Bucket items;
  };

  [[nodiscard]] std::size_t home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (slots_.size() - 1);
  }

  // The slot of `key`, or the free slot where it would go.
  [[nodiscard]] std::size_t probe(std::uint64_t key) const {
    std::size_t mask = slots_.size() - 1;
    std::size_t i = home(key);
    while (!slots_[i].items.empty() && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }

  // Frees slot i: each later key of its probe run whose home is not between i and it moves
  // back into the hole, so every key stays reachable from its home without gaps.
  void remove_slot(std::size_t i) {
    std::size_t mask = slots_.size() - 1;
    for (std::size_t j = (i + 1) & mask; !slots_[j].items.empty(); j = (j + 1) & mask) {
      std::size_t k = home(slots_[j].key);
      bool stays = i <= j ? (i < k && k <= j) : (i < k || k <= j);
      if (stays) continue;
      slots_[i].key = slots_[j].key;
      slots_[i].items = std::move(slots_[j].items);
      i = j;
    }
    slots_[i].items.clear();
    --used_;
    // Half the array when an eighth is used: a quarter then, so it takes three times the keys
    // to grow again (no rebuilding back and forth as a search's keys rise and fall).
    if (shrinks_ && slots_.size() > 16 && 8 * used_ < slots_.size()) rebuild(slots_.size() / 2);
  }

  // A new array of `size` slots (a power of two) with every bucket.
  void rebuild(std::size_t size) {
    std::vector<Slot> old = std::move(slots_);
    slots_ = std::vector<Slot>(size);
    used_ = 0;
    for (Slot& s : old) {
      if (s.items.empty()) continue;
      Slot& d = slots_[probe(s.key)];
      d.key = s.key;
      d.items = std::move(s.items);
      ++used_;
    }
  }

  std::vector<Slot> slots_;  // a power of two in size, at most three quarters used
  std::size_t used_ = 0;     // slots holding a key (each with a non-empty bucket)
  bool shrinks_ = true;
};

}  // namespace fas
