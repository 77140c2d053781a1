// A set of a graph's parts as bits: node part sets, op children and their unions.
#pragma once

#include <bit>
#include <cstdint>
#include <functional>

#include <boost/container/small_vector.hpp>

namespace fas::andor {

class PartSet {
 public:
  PartSet() = default;
  explicit PartSet(std::size_t parts) : words_((parts + 63) / 64, 0) {}

  void insert(std::size_t part) { words_[part / 64] |= std::uint64_t{1} << (part % 64); }
  [[nodiscard]] bool contains(std::size_t part) const {
    return part / 64 < words_.size() && (words_[part / 64] >> (part % 64)) & 1;
  }
  [[nodiscard]] std::size_t count() const {
    std::size_t n = 0;
    for (auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  [[nodiscard]] bool intersects(const PartSet& o) const {
    for (std::size_t i = 0; i < words_.size() && i < o.words_.size(); ++i)
      if (words_[i] & o.words_[i]) return true;
    return false;
  }
  PartSet& operator|=(const PartSet& o) {
    if (o.words_.size() > words_.size()) words_.resize(o.words_.size(), 0);
    for (std::size_t i = 0; i < o.words_.size(); ++i) words_[i] |= o.words_[i];
    return *this;
  }
  [[nodiscard]] PartSet operator&(const PartSet& o) const {
    PartSet r = *this;
    for (std::size_t i = 0; i < r.words_.size(); ++i) r.words_[i] &= i < o.words_.size() ? o.words_[i] : 0;
    return r;
  }
  [[nodiscard]] PartSet minus(const PartSet& o) const {
    PartSet r = *this;
    for (std::size_t i = 0; i < r.words_.size() && i < o.words_.size(); ++i) r.words_[i] &= ~o.words_[i];
    return r;
  }
  friend bool operator==(const PartSet& a, const PartSet& b) {
    std::size_t n = std::max(a.words_.size(), b.words_.size());
    for (std::size_t i = 0; i < n; ++i)
      if ((i < a.words_.size() ? a.words_[i] : 0) != (i < b.words_.size() ? b.words_[i] : 0)) return false;
    return true;
  }
  [[nodiscard]] std::size_t hash() const {
    std::size_t h = 0;
    for (auto w : words_) h = h * 1000003u ^ std::hash<std::uint64_t>{}(w);
    return h;
  }
  // Calls f(part) for each part in increasing order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < words_.size(); ++i)
      for (std::uint64_t w = words_[i]; w; w &= w - 1) f(i * 64 + static_cast<std::size_t>(std::countr_zero(w)));
  }

 private:
  boost::container::small_vector<std::uint64_t, 1> words_;
};

}  // namespace fas::andor
