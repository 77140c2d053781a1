// A firing's tuples (the facts it adds, or the actions it emits), flat: one buffer of values and
// where each tuple ends, so that evaluating one firing after another into the same object
// allocates nothing once it has grown, and the generated code's values (a native module's) are
// taken in one copy. Read as a list of spans; a schedule or a report that keeps them takes them
// as vectors (the conversion).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>


#include "detail/value.h"

namespace fas {

class Tuples {
 public:
  [[nodiscard]] std::size_t size() const { return ends_.size(); }
  [[nodiscard]] bool empty() const { return ends_.empty(); }
  [[nodiscard]] std::span<const Value> operator[](std::size_t i) const {
    std::uint32_t begin = i == 0 ? 0 : ends_[i - 1];
    return {values_.data() + begin, ends_[i] - begin};
  }

  class Iterator {
   public:
    using value_type = std::span<const Value>;
    using difference_type = std::ptrdiff_t;
    Iterator() = default;
    Iterator(const Tuples* t, std::size_t i) : t_(t), i_(i) {}
    std::span<const Value> operator*() const { return (*t_)[i_]; }
    Iterator& operator++() {
      ++i_;
      return *this;
    }
    Iterator operator++(int) {
      Iterator was = *this;
      ++i_;
      return was;
    }
    friend bool operator==(const Iterator& a, const Iterator& b) { return a.i_ == b.i_; }

   private:
    const Tuples* t_ = nullptr;
    std::size_t i_ = 0;
  };
  [[nodiscard]] Iterator begin() const { return {this, 0}; }
  [[nodiscard]] Iterator end() const { return {this, size()}; }

  void clear() {
    values_.clear();
    ends_.clear();
  }
  // A tuple of `n` fields at the end: its values, to be written (they are integer 0 until then).
  std::span<Value> add(std::size_t n) {
    std::size_t begin = values_.size();
    values_.resize(begin + n, Value::integer(0));
    ends_.push_back(static_cast<std::uint32_t>(values_.size()));
    return {values_.data() + begin, n};
  }
  void push_back(std::span<const Value> t) {
    values_.insert(values_.end(), t.begin(), t.end());
    ends_.push_back(static_cast<std::uint32_t>(values_.size()));
  }

  // The tuples as vectors: what a schedule step, a report or a firing record keeps.
  [[nodiscard]] std::vector<std::vector<Value>> vectors() const {
    std::vector<std::vector<Value>> out;
    out.reserve(size());
    for (std::span<const Value> t : *this) out.emplace_back(t.begin(), t.end());
    return out;
  }
  operator std::vector<std::vector<Value>>() const { return vectors(); }  // NOLINT: a firing's tuples kept

  friend bool operator==(const Tuples& a, const Tuples& b) { return a.ends_ == b.ends_ && a.values_ == b.values_; }
  friend bool operator==(const Tuples& a, const std::vector<std::vector<Value>>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!std::equal(a[i].begin(), a[i].end(), b[i].begin(), b[i].end())) return false;
    return true;
  }

 private:
  std::vector<Value> values_;
  std::vector<std::uint32_t> ends_;  // per tuple, where its values end
};

}  // namespace fas
