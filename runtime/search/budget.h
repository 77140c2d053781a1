// The limits of one search, kept for the whole of it (the first dive and every IDA* iteration):
// nodes, wall time, resident memory, and a host's or a signal's request to stop. The clock is
// read at every node while a time limit is set, so a limit smaller than one iteration still ends
// the search (a clock read costs ~25 ns; a node 1-4 us).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "detail/search.h"

namespace fas::search {

class Budget {
 public:
  // The clock runs from `start` (a parallel search's threads count from the search's start).
  explicit Budget(const SearchOptions& o, std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now())
      : o_(o), start_(start) {}

  // Counts one node; true once a limit is reached (and from then on). `nodes` are the nodes
  // counted against max_nodes so far.
  bool spent(std::uint64_t nodes);
  [[nodiscard]] bool any_limit() const { return o_.max_nodes || o_.time_limit > 0 || o_.max_memory_mb; }
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // "", or the limit that ended the search.
  [[nodiscard]] const std::string& stopped_by() const { return stopped_by_; }

 private:
  const SearchOptions& o_;
  std::chrono::steady_clock::time_point start_;
  std::uint64_t calls_ = 0;
  std::string stopped_by_;
};

// The process's resident memory in MiB (Linux's /proc/self/statm; 0 where it cannot be read).
std::size_t resident_mb();

}  // namespace fas::search
