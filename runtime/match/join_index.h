// A join node's hash index: the tokens (left) or facts (right) under each join key. Open
// addressing with linear probing in one array, so a probe costs one cache line, not a walk
// through linked nodes; a new key allocates nothing (a bucket holds two items inline). A key
// whose bucket empties keeps its slot, vacant, for its items' coming back: a search's facts
// come and go under the same keys at every node, and removing the key (shifting its probe run
// back) was 1.6% of the two-robot cell's native instructions, before putting it in again. The
// vacant slots go when the array is rebuilt, at three quarters full of keys, live or vacant: to
// the size its live keys need, larger or smaller, so memory follows the live keys (at the adds
// after they go) even when keys never come back (ever-new seat numbers, ids). Pointers to
// buckets stay valid until the next add of this index.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>


namespace fas {

// MurmurHash3's finalizer: every input bit reaches every output bit. The one definition for the
// runtime (detail/hash.h includes it) and for the native back end's generated code, which reads
// this header alone (copied beside its sources as fasc_join_index.h).
constexpr std::uint64_t avalanche(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xFF51AFD7ED558CCDull;
  x ^= x >> 33;
  x *= 0xC4CEB9FE1A85EC53ull;
  return x ^ (x >> 33);
}

// A join key: the hash of the probed fields, in order from 0 (equal fields, equal keys), each
// field as its 64 bits and its kind. One avalanche a field, of the key so far and the field: one
// definition for the interpreter's joins (match/rete_matcher.cpp) and the generated code's. Two
// avalanches a field (the field's own, then the key's) were 40% of a generated whole join's
// instructions, and four (hash_value's) were the interpreter's. A multiply and a rotation alone
// were fewer still, but the cell's indexes of ids in sequence then clustered (cell.clp at 100k
// facts, native: +19%).
constexpr std::uint64_t join_key(std::uint64_t h, std::uint64_t bits, std::uint64_t kind) {
  return avalanche(h ^ (bits + 0x9E3779B97F4A7C15ull * (kind + 1)));
}

// The items under one key: two inline, more in an array of their own. 16 bytes (a
// small_vector of the same inline size is 32), so an index slot is 24. Free (capacity 0, in a
// slot with no key) until claimed.
class JoinBucket {
 public:
  JoinBucket() = default;
  JoinBucket(const JoinBucket&) = delete;
  JoinBucket& operator=(const JoinBucket&) = delete;
  JoinBucket(JoinBucket&& o) noexcept : size_(o.size_), cap_(o.cap_), u_(o.u_) { o.size_ = 0, o.cap_ = 0; }
  JoinBucket& operator=(JoinBucket&& o) noexcept {
    if (this != &o) {
      release();
      size_ = o.size_;
      cap_ = o.cap_;
      u_ = o.u_;
      o.size_ = 0;
      o.cap_ = 0;
    }
    return *this;
  }
  ~JoinBucket() { release(); }

  [[nodiscard]] std::uint32_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] const std::uint32_t* begin() const { return data(); }
  [[nodiscard]] const std::uint32_t* end() const { return data() + size_; }
  [[nodiscard]] std::uint32_t operator[](std::size_t i) const { return data()[i]; }

  // Free: never claimed (its slot has no key).
  [[nodiscard]] bool free() const { return cap_ == 0; }
  void claim() { cap_ = kInline; }

  void push_back(std::uint32_t v) {  // claimed
    if (size_ == cap_) grow();
    data()[size_++] = v;
  }
  // Removes the item at i, the last one taking its place.
  void swap_remove(std::uint32_t i) {
    std::uint32_t* d = data();
    d[i] = d[size_ - 1];
    --size_;
  }

 private:
  static constexpr std::uint32_t kInline = 2;
  [[nodiscard]] std::uint32_t* data() { return cap_ <= kInline ? u_.items : u_.heap; }
  [[nodiscard]] const std::uint32_t* data() const { return cap_ <= kInline ? u_.items : u_.heap; }
  void grow() {
    auto* bigger = new std::uint32_t[2 * cap_];
    std::copy(data(), data() + size_, bigger);
    release();
    u_.heap = bigger;
    cap_ *= 2;
  }
  void release() {
    if (cap_ > kInline) delete[] u_.heap;
  }
  std::uint32_t size_ = 0, cap_ = 0;
  union Items {
    std::uint32_t items[kInline];
    std::uint32_t* heap;
  } u_{};
};

class JoinIndex {
 public:
  using Bucket = JoinBucket;

  JoinIndex() = default;
  // `shrinks` false: a rebuild never makes the array smaller (for an index whose live keys fall
  // and rise again and again, where a smaller array would only grow back).
  explicit JoinIndex(bool shrinks) : shrinks_(shrinks) {}

  void add(std::uint64_t key, std::uint32_t item) {
    if (4 * (used_ + 1) > 3 * slots_.size()) rebuild();
    Slot& s = slots_[probe(key)];
    if (s.items.free()) {
      s.key = key;
      s.items.claim();
      ++used_;
    }
    if (s.items.empty()) ++live_;
    s.items.push_back(item);
  }

  void erase(std::uint64_t key, std::uint32_t item) {
    if (slots_.empty()) return;
    Bucket& b = slots_[probe(key)].items;
    // From the back: what goes first is most often what came last (a search undoes its
    // firings in reverse), and a large bucket is then not scanned whole.
    for (std::uint32_t k = b.size(); k-- > 0;) {
      if (b[k] != item) continue;
      b.swap_remove(k);
      if (b.empty()) --live_;  // the key stays, vacant
      return;
    }
  }

  // Keys with items (tests).
  [[nodiscard]] std::size_t keys() const { return live_; }
  // The array's size in slots (tests: memory follows the live keys).
  [[nodiscard]] std::size_t capacity() const { return slots_.size(); }

  // The items under `key`, or nullptr.
  [[nodiscard]] const Bucket* find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    const Slot& s = slots_[probe(key)];
    return s.items.empty() ? nullptr : &s.items;
  }

 private:
  struct Slot {  // free when its bucket is free (no key); vacant when its bucket is empty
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
    while (!slots_[i].items.free() && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }

  // A new array with the live keys alone (the vacant ones go), the least power of two that they
  // and the key to come fill to three eighths at most, so that three eighths of it are left for
  // new keys before the next rebuild; for an index that does not shrink (whose keys all come
  // back), never smaller than now.
  void rebuild() {
    std::size_t size = 16;
    while (8 * (live_ + 1) > 3 * size) size *= 2;
    if (!shrinks_) size = std::max(size, slots_.size());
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

  std::vector<Slot> slots_;  // a power of two in size, at most three quarters keyed
  std::size_t used_ = 0;     // slots holding a key (live or vacant)
  std::size_t live_ = 0;     // of them, with a non-empty bucket
  bool shrinks_ = true;
};

}  // namespace fas
