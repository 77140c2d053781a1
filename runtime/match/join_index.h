// A join node's hash index: the tokens (left) or facts (right) under each join key. A bucket
// that empties stays, so that a key whose items come and go at every search node (the usual
// case: a fact deleted by a firing and put back by its undo) costs no allocation; the empty
// buckets are swept once they outnumber the others four to one (and a thousand), so keys never
// seen again do not pile up.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include <boost/container/small_vector.hpp>

namespace fas {

class JoinIndex {
 public:
  using Bucket = boost::container::small_vector<std::uint32_t, 2>;

  void add(std::uint64_t key, std::uint32_t item) {
    auto [it, inserted] = map_.try_emplace(key);
    if (!inserted && it->second.empty()) --empty_;  // an emptied bucket in use again
    it->second.push_back(item);
  }

  void erase(std::uint64_t key, std::uint32_t item) {
    auto it = map_.find(key);
    if (it == map_.end()) return;
    Bucket& b = it->second;
    auto pos = std::find(b.begin(), b.end(), item);
    if (pos == b.end()) return;
    *pos = b.back();
    b.pop_back();
    if (!b.empty()) return;
    ++empty_;
    if (empty_ > 1024 && empty_ > 4 * (map_.size() - empty_)) sweep();
  }

  // Keys held, emptied buckets included (memory accounting, tests).
  [[nodiscard]] std::size_t keys() const { return map_.size(); }

  // The items under `key`, or nullptr.
  [[nodiscard]] const Bucket* find(std::uint64_t key) const {
    auto it = map_.find(key);
    return it == map_.end() || it->second.empty() ? nullptr : &it->second;
  }

 private:
  void sweep() {
    for (auto it = map_.begin(); it != map_.end();)
      it = it->second.empty() ? map_.erase(it) : std::next(it);
    empty_ = 0;
  }

  std::unordered_map<std::uint64_t, Bucket> map_;
  std::size_t empty_ = 0;
};

}  // namespace fas
