// Why a rule is or is not enabled in a state (issue 16): CLIPS's `(matches)` made readable. For
// each rule (and the goal) it finds the longest run of conditions, in the order the network
// joins them, that some facts satisfy together; names the condition that fails after it, with
// the partial match's bindings put in; and says what blocks it: no fact of the pattern, the facts
// of its state that fail a test (the ones that came closest), or the facts a `not` sees.
// It reads the working memory only (not the network's memories), as the naive matcher does.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "detail/compiled_rules.h"
#include "detail/working_memory.h"
#include "fas/time.h"

namespace fas {

struct ExplainLimits {
  std::size_t max_steps = 2'000'000;  // facts tried per rule; past it the answer is marked cut
  std::size_t max_closest = 3;        // the closest facts listed per failing condition
};

struct Explanation {
  std::string name;  // the rule's, or "goal"
  bool is_goal = false;
  bool unconditional = false;
  std::vector<std::string> conditions;  // as the network joins them, tests included
  std::size_t matches = 0;              // enabled when above 0
  bool cut = false;                     // the step budget ended the search: counts are lower bounds
  // When there is no match:
  std::size_t held = 0;  // the first `held` conditions hold together...
  std::vector<std::pair<std::string, Value>> bindings;  // ...binding these variables
  std::vector<std::vector<Value>> partial;                    // ...on these facts
  std::string failing;                // condition `held`, the bound values put in
  std::string why;                    // what keeps it from holding
  struct Near {
    std::vector<Value> fact;
    std::string reason;  // the test it fails (empty for a fact a `not` sees)
  };
  std::vector<Near> closest;          // facts of its state that came closest
  // Facts on the delayed list that would meet the failing condition's pattern and joins once
  // they arrive (its tests aside), with when: why a rule is not enabled yet.
  struct Coming {
    std::vector<Value> fact;
    Time at;
  };
  std::vector<Coming> coming;
  std::string failing_plain;          // the failing condition as written
  std::size_t closest_total = 0;      // how many such facts there are

  [[nodiscard]] bool enabled() const { return matches > 0; }
};

// The delayed list, for `Explanation::coming`: each fact with when it arrives.
using PendingList = std::vector<std::pair<Time, std::vector<Value>>>;

// Every rule of `rs` in declaration order, over the facts of `wm` (and those of `pending` on
// their way).
std::vector<Explanation> explain_rules(const CompiledRules& rs, const WorkingMemory& wm, const PendingList& pending = {},
                                       const ExplainLimits& limits = {});
// The goal (nothing when the rule set has none).
std::vector<Explanation> explain_goal(const CompiledRules& rs, const WorkingMemory& wm, const PendingList& pending = {},
                                      const ExplainLimits& limits = {});

}  // namespace fas
