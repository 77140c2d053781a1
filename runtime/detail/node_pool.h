// An allocator for node-based containers (std::set, std::map) whose nodes come and go all the
// time: freed nodes go on a free list and are handed out again, one pointer pop or push each, and
// the blocks behind them are released only with the pool. A block's nodes are handed out in
// order as they are first wanted, so the part of a block never used is never touched (a page's
// first touch is the kernel zeroing it: about a millisecond a MiB in this virtual machine; the
// last blocks are of 64 Ki nodes). One pool per owner (an agenda), so owners in different
// threads share nothing. std::pmr's unsynchronized pool did the same job at several times the
// cost a node (its size classes and chunk searches).
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace fas {

class NodePool {
 public:
  NodePool() = default;
  NodePool(const NodePool&) = delete;
  NodePool& operator=(const NodePool&) = delete;

  // Storage for one node of `size` bytes; every node of a pool has the same size (the first
  // asked for), which is what a container's rebound node allocator asks.
  void* allocate(std::size_t size) {
    if (size_ == 0) size_ = std::max(size, sizeof(Free));
    if (size != size_) return ::operator new(size);
    if (free_) {
      Free* f = free_;
      free_ = f->next;
      return f;
    }
    if (next_ == end_) refill();
    void* p = next_;
    next_ += stride_;
    return p;
  }
  void deallocate(void* p, std::size_t size) {
    if (size != size_) {
      ::operator delete(p);
      return;
    }
    free_ = new (p) Free{free_};
  }

 private:
  struct Free {
    Free* next;
  };
  static constexpr std::size_t kAlign = alignof(std::max_align_t);
  // A new block, its nodes not yet handed out: next_ to end_.
  void refill() {
    stride_ = (size_ + kAlign - 1) / kAlign * kAlign;
    std::size_t count = blocks_.empty() ? 64 : 64u << std::min<std::size_t>(blocks_.size(), 10);
    auto& block = blocks_.emplace_back(new std::max_align_t[(stride_ * count + kAlign - 1) / kAlign]);
    next_ = reinterpret_cast<unsigned char*>(block.get());
    end_ = next_ + stride_ * count;
  }

  std::size_t size_ = 0, stride_ = 0;
  Free* free_ = nullptr;
  unsigned char* next_ = nullptr;  // the current block's first node never handed out
  unsigned char* end_ = nullptr;
  std::vector<std::unique_ptr<std::max_align_t[]>> blocks_;
};

// The standard allocator interface over a NodePool: single objects from the pool, arrays (which
// a node container never asks for) from the heap.
template <class T>
struct NodeAllocator {
  using value_type = T;
  NodePool* pool;
  explicit NodeAllocator(NodePool* p) : pool(p) {}
  template <class U>
  NodeAllocator(const NodeAllocator<U>& o) : pool(o.pool) {}  // NOLINT: rebinding converts implicitly
  T* allocate(std::size_t n) {
    if (n != 1) return static_cast<T*>(::operator new(n * sizeof(T)));
    return static_cast<T*>(pool->allocate(sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    if (n != 1) {
      ::operator delete(p);
      return;
    }
    pool->deallocate(p, sizeof(T));
  }
  template <class U>
  bool operator==(const NodeAllocator<U>& o) const { return pool == o.pool; }
};

}  // namespace fas
