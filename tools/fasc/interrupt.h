// SIGINT and SIGTERM during a search or a chain run: the first one asks the run to stop at its
// next step (it prints what it has and exits 130); a second one ends the process at once, as
// the default action would. Scoped: the handlers are restored when it is destroyed.
#pragma once

#include <atomic>
#include <csignal>

namespace fas::cli {

class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // The flag the search polls (SearchOptions::interrupt).
  [[nodiscard]] const std::atomic<bool>* flag() const;
  [[nodiscard]] bool requested() const { return flag()->load(std::memory_order_relaxed); }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

}  // namespace fas::cli
