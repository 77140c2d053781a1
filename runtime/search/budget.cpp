#include "search/budget.h"

#include <unistd.h>

#include <fstream>

namespace fas::search {

std::size_t resident_mb() {
  std::ifstream in("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  if (!(in >> size >> resident)) return 0;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) / (1024 * 1024);
}

bool Budget::spent(std::uint64_t nodes) {
  if (!stopped_by_.empty()) return true;
  ++calls_;
  if (o_.interrupt && o_.interrupt->load(std::memory_order_relaxed)) stopped_by_ = "interrupted";
  else if (o_.max_nodes && nodes >= o_.max_nodes) stopped_by_ = "max-nodes";
  else if (o_.time_limit > 0 && seconds() >= o_.time_limit) stopped_by_ = "time-limit";
  // Reading /proc costs a few microseconds: every 1,024 nodes (the tables grow far slower).
  else if (o_.max_memory_mb && (calls_ & 1023) == 1 && resident_mb() >= o_.max_memory_mb) stopped_by_ = "max-memory";
  return !stopped_by_.empty();
}

}  // namespace fas::search
