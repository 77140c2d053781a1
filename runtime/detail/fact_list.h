// A list of facts (a rule set's initial facts, a firing's adds or actions) as one array of values
// and where each fact ends: a million facts loaded from a data file are two allocations, not a
// million, and they are read in order, as the environment inserts them; evaluating one firing
// after another into the same lists allocates nothing once they have grown.
#pragma once

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <span>
#include <utility>
#include <vector>

#include "detail/value.h"

namespace fas {

class FactList {
 public:
  FactList() = default;
  // Any range of facts, each a range of values (a std::vector<std::vector<Value>>, say).
  template <class Facts>
  explicit FactList(const Facts& facts) {
    for (const auto& f : facts) push_back(std::span<const Value>(f.data(), f.size()));
  }

  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = std::span<const Value>;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = std::span<const Value>;

    iterator() = default;
    iterator(const FactList* list, std::size_t i) : list_(list), i_(i) {}
    std::span<const Value> operator*() const { return (*list_)[i_]; }
    iterator& operator++() {
      ++i_;
      return *this;
    }
    iterator operator++(int) {
      iterator was = *this;
      ++i_;
      return was;
    }
    friend bool operator==(const iterator& a, const iterator& b) { return a.i_ == b.i_; }

   private:
    const FactList* list_ = nullptr;
    std::size_t i_ = 0;
  };

  [[nodiscard]] std::size_t size() const { return ends_.size(); }
  [[nodiscard]] bool empty() const { return ends_.empty(); }
  // The values of every fact together.
  [[nodiscard]] std::size_t values() const { return values_.size(); }
  [[nodiscard]] std::span<const Value> operator[](std::size_t i) const {
    std::size_t begin = i == 0 ? 0 : ends_[i - 1];
    return {values_.data() + begin, ends_[i] - begin};
  }
  [[nodiscard]] iterator begin() const { return {this, 0}; }
  [[nodiscard]] iterator end() const { return {this, ends_.size()}; }

  void reserve(std::size_t facts, std::size_t values) {
    ends_.reserve(facts);
    values_.reserve(values);
  }
  void push_back(std::span<const Value> fact) {
    values_.insert(values_.end(), fact.begin(), fact.end());
    ends_.push_back(values_.size());
  }
  void push_back(std::initializer_list<Value> fact) { push_back(std::span<const Value>(fact.begin(), fact.size())); }
  // A fact of `n` fields at the end: its values, to be written (integer 0 until then).
  std::span<Value> add(std::size_t n) {
    std::size_t begin = values_.size();
    values_.resize(begin + n, Value::integer(0));
    ends_.push_back(values_.size());
    return {values_.data() + begin, n};
  }
  // The first n facts kept, the others gone (their room kept).
  void truncate(std::size_t n) {
    if (n >= ends_.size()) return;
    values_.erase(values_.begin() + static_cast<std::ptrdiff_t>(begin_of(n)), values_.end());
    ends_.resize(n);
  }
  // Empty, its room kept.
  void clear() {
    values_.clear();
    ends_.clear();
  }
  // Where fact i's values begin in values_.
  [[nodiscard]] std::size_t begin_of(std::size_t i) const { return i == 0 ? 0 : ends_[i - 1]; }
  [[nodiscard]] std::size_t end_of(std::size_t i) const { return ends_[i]; }
  // Every fact's values, in order, leaving the list empty of them (a working memory adopts them
  // as its fields' pool: working_memory.h, adopt_fields).
  [[nodiscard]] std::vector<Value> take_values() { return std::exchange(values_, {}); }

  // The facts as vectors (it allocates, so each use names it; no implicit conversion): what a
  // schedule step, a report or a firing record keeps of a firing's.
  [[nodiscard]] std::vector<std::vector<Value>> vectors() const {
    std::vector<std::vector<Value>> out;
    out.reserve(size());
    for (std::span<const Value> f : *this) out.emplace_back(f.begin(), f.end());
    return out;
  }

  friend bool operator==(const FactList&, const FactList&) = default;
  friend bool operator==(const FactList& a, const std::vector<std::vector<Value>>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!std::equal(a[i].begin(), a[i].end(), b[i].begin(), b[i].end())) return false;
    return true;
  }

 private:
  std::vector<Value> values_;
  std::vector<std::size_t> ends_;  // per fact: one past its last value in values_
};

}  // namespace fas
