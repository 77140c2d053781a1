// The search's first schedule under a budget, found fast: greedy probes from the start (least f,
// random ties, no backtracking, each improving on the best so far), then, if none reached the
// goal, depth-first dives that take the child of least f first and backtrack out of dead ends,
// never entering an environment twice, under a growing limit on f. Both search the same space as
// IDA* (waiting only where --wait allows it), so the makespan bounds the optimum from above while
// IDA*'s bounds rise from below; when the bound reaches it, it is optimal.
#pragma once

#include <cstdint>
#include <vector>

#include "detail/search.h"
#include "search/budget.h"

namespace fas::search {

struct DiveResult {
  bool found = false;
  Time makespan;
  std::vector<PlanStep> schedule;
  std::uint64_t expanded = 0;
};

// At most `max_nodes` expansions and `max_seconds` of the budget's clock (0: no cap of its own),
// and never past `budget`.
DiveResult dive(const CompiledRules& rs, const SearchOptions& o, Budget& budget, std::uint64_t max_nodes, double max_seconds);

}  // namespace fas::search
