// The fields of many facts in one array, each fact's at an (offset, arity); a place freed is
// taken again by the next fact of the same arity, so facts coming and going (a search's every
// node) allocate nothing once the array has grown. The working memory keeps its facts' fields
// here, and the environment its delayed facts', so an entry that moves (a sorted delayed list's)
// moves a few words, not the fields.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "detail/value.h"

namespace fas {

class FieldPool {
 public:
  // Stores `fields`; their offset.
  std::uint32_t put(std::span<const Value> fields) {
    auto arity = fields.size();
    std::uint32_t offset;
    if (arity < free_.size() && !free_[arity].empty()) {
      offset = free_[arity].back();
      free_[arity].pop_back();
    } else {
      offset = static_cast<std::uint32_t>(values_.size());
      values_.resize(values_.size() + arity, Value::integer(0));
    }
    std::copy(fields.begin(), fields.end(), values_.begin() + offset);
    return offset;
  }
  // The place at `offset` (put() with `arity` fields) is free.
  void free(std::uint32_t offset, std::uint16_t arity) {
    if (arity >= free_.size()) free_.resize(arity + 1);
    free_[arity].push_back(offset);
  }
  [[nodiscard]] std::span<const Value> get(std::uint32_t offset, std::uint16_t arity) const { return {values_.data() + offset, arity}; }

 private:
  std::vector<Value> values_;
  std::vector<std::vector<std::uint32_t>> free_;  // by arity: offsets to reuse
};

}  // namespace fas
