// The scheduler of seed 000, section 4: IDA* over environments, minimising the time at which the
// goal holds (the makespan). Each enhancement can be switched off to measure it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fas/rule_set.h"

namespace fas {

// Where a running search is, for a progress display.
struct SearchProgress {
  std::uint64_t iteration = 0;
  double bound = 0;
  std::uint64_t expanded = 0;
  double seconds = 0;
};

struct SearchOptions {
  bool sort = true;     // Sort: children by f (here: by priority when h ties)
  bool cycle = true;    // Cycle: prune a state already on the path
  bool trans = true;    // Trans: a transposition table of searched states
  bool commute = true;  // firings at one instant that commute: one order only
  std::size_t tt_mb = 64;
  bool wait = false;    // also wait for the next event when something is enabled
  bool naive = false;   // rematch every node (seed 000's Algorithms 1-2) instead of deltas
  std::uint64_t max_nodes = 0;  // 0: no limit
  double time_limit = 0;        // seconds; 0: no limit
  // Called about once a second while the search runs (when set), and once when it ends.
  std::function<void(const SearchProgress&)> on_progress;
  std::function<void()> on_progress_end;
};

struct ScheduleStep {
  double time = 0;
  RuleId rule;
  std::vector<std::vector<Value>> actions;
  double duration = 0;
};

struct SearchStats {
  std::uint64_t iterations = 0, expanded = 0, generated = 0, tt_hits = 0, cycle_prunes = 0,
                commute_prunes = 0;
  double seconds = 0;
};

struct SearchResult {
  bool found = false;
  bool optimal = false;      // proven: IDA* with an admissible estimate finished
  std::string stopped_by;    // "", "max-nodes" or "time-limit"
  double makespan = 0;
  std::vector<ScheduleStep> schedule;
  SearchStats stats;
};

// Throws RunError when a rule's right-hand side cannot be computed.
SearchResult plan_schedule(const RuleSet& rs, const SearchOptions& options);

}  // namespace fas
