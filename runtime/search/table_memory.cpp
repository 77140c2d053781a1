#include "search/table_memory.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>
#include <utility>

namespace fas::search {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

TableMemory::TableMemory(std::size_t bytes) {
  if (bytes == 0) return;
  if (bytes < kHugePage) {
    // No huge page to gain: malloc's, which a search after a search takes again without a fault
    // (the simulator's decisions: a table of 1 MiB each, mapped afresh 256 faults a decision).
    data_ = std::calloc(bytes, 1);
    if (!data_) throw std::bad_alloc();
    size_ = bytes;
    return;
  }
  // Mapped with one huge page to spare and the ends cut off, so that it starts at a huge page's
  // boundary and all of it can be huge pages.
  void* p = mmap(nullptr, bytes + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  auto* base = static_cast<char*>(p);
  auto at = reinterpret_cast<std::uintptr_t>(base);
  std::size_t head = ((at + kHugePage - 1) & ~(kHugePage - 1)) - at;
  if (head) munmap(base, head);
  munmap(base + head + bytes, kHugePage - head);
  base += head;
#ifdef MADV_HUGEPAGE
  madvise(base, bytes, MADV_HUGEPAGE);  // advice: where the kernel has no huge pages, 4 KiB ones
#endif
  data_ = base;
  size_ = bytes;
}

void TableMemory::release() {
  if (!data_) return;
  if (size_ < kHugePage) std::free(data_);
  else munmap(data_, size_);
  data_ = nullptr;
  size_ = 0;
}

TableMemory::TableMemory(TableMemory&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}

TableMemory& TableMemory::operator=(TableMemory&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

TableMemory::~TableMemory() { release(); }

}  // namespace fas::search
