// A large table's memory, for a table read at random (the transposition table): zero, its pages
// mapped only as they are first touched, and from 2 MiB on, anonymous pages of its own on
// transparent huge pages where the kernel has them. A lookup in a table of 64 MiB on 4 KiB pages misses the TLB nearly every time,
// as well as the cache; on 2 MiB pages the whole table is 32 TLB entries. A process's malloc puts
// its memory on huge pages only when told so at its start (fasc's own start does that,
// tools/fasc/huge_pages.h), which a host that embeds the search does not; so the table asks for
// its pages itself.
#pragma once

#include <cstddef>

namespace fas::search {

class TableMemory {
 public:
  TableMemory() = default;
  // `bytes` of zeros; std::bad_alloc when the system has not the address space.
  explicit TableMemory(std::size_t bytes);
  TableMemory(TableMemory&& other) noexcept;
  TableMemory& operator=(TableMemory&& other) noexcept;
  TableMemory(const TableMemory&) = delete;
  TableMemory& operator=(const TableMemory&) = delete;
  ~TableMemory();

  [[nodiscard]] void* data() const { return data_; }
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  void release();

  void* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace fas::search
