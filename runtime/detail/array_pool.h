// Many variable-length arrays of T in one vector, each at an (offset, length); a place freed is
// taken again by the next array of the same length, so arrays coming and going (a search's every
// node) allocate nothing once the vector has grown. The working memory keeps its facts' fields
// here and the environment its delayed facts' (FieldPool: an entry that moves, a sorted delayed
// list's, moves a few words, not the fields), and the RETE interpreter its tokens' facts.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "detail/value.h"

namespace fas {

template <class T>
class ArrayPool {
 public:
  // A place for `length` items (their values left as they were); its offset.
  std::uint32_t take(std::size_t length) {
    if (has_free(length)) {
      std::uint32_t offset = free_[length].back();
      free_[length].pop_back();
      return offset;
    }
    auto offset = static_cast<std::uint32_t>(items_.size());
    items_.resize(items_.size() + length, filler_);
    return offset;
  }
  // Stores `items`; their offset.
  std::uint32_t put(std::span<const T> items) {
    if (has_free(items.size())) {
      std::uint32_t offset = take(items.size());
      std::copy(items.begin(), items.end(), items_.begin() + offset);
      return offset;
    }
    auto offset = static_cast<std::uint32_t>(items_.size());
    items_.insert(items_.end(), items.begin(), items.end());  // written once, not filled first
    return offset;
  }
  // The place at `offset` (taken with `length` items) is free.
  void free(std::uint32_t offset, std::size_t length) {
    if (length >= free_.size()) free_.resize(length + 1);
    free_[length].push_back(offset);
  }
  // An empty pool takes `items` as its own: arrays already laid out in it, each at the offset
  // where it starts (a data file's facts, without a copy).
  void adopt(std::vector<T> items) {
    if (!items_.empty()) throw std::logic_error("array pool: adopting arrays into a pool that holds some");
    items_ = std::move(items);
  }
  [[nodiscard]] bool empty() const { return items_.empty(); }
  // Room for `more` items beyond those taken, without growing.
  void reserve(std::size_t more) { items_.reserve(items_.size() + more); }
  [[nodiscard]] std::span<const T> get(std::uint32_t offset, std::size_t length) const { return {items_.data() + offset, length}; }
  // Where the items start (until the pool grows or adopts).
  [[nodiscard]] const T* data() const { return items_.data(); }
  [[nodiscard]] const T& operator[](std::size_t i) const { return items_[i]; }
  T& operator[](std::size_t i) { return items_[i]; }

  explicit ArrayPool(T filler = T()) : filler_(filler) {}

 private:
  [[nodiscard]] bool has_free(std::size_t length) const { return length < free_.size() && !free_[length].empty(); }
  std::vector<T> items_;
  std::vector<std::vector<std::uint32_t>> free_;  // by length: offsets to reuse
  T filler_;
};

// Facts' fields.
using FieldPool = ArrayPool<Value>;

}  // namespace fas
