// The search's first schedule, found fast: one depth-first dive that takes the child of least f
// first and backtracks out of dead ends, never entering an environment twice. It searches the
// same space as IDA* (waiting only where --wait allows it), so its makespan bounds the optimum
// from above while IDA*'s bounds rise from below; when the bound reaches it, it is optimal.
#pragma once

#include <cstdint>
#include <vector>

#include "fas/search.h"
#include "search/budget.h"

namespace fas::search {

struct DiveResult {
  bool found = false;
  Time makespan;
  std::vector<ScheduleStep> schedule;
  std::uint64_t expanded = 0;
};

// At most `max_nodes` expansions and `max_seconds` of the budget's clock (0: no cap of its own),
// and never past `budget`.
DiveResult dive(const RuleSet& rs, const SearchOptions& o, Budget& budget, std::uint64_t max_nodes, double max_seconds);

}  // namespace fas::search
