// Replays a schedule against a rule set (issue 16): each step, a rule at a time (and the actions
// it emits, when given), must be enabled then; the goal must hold once the steps are done and
// their facts have arrived. The schedule may be a plan's, a hand-made one or another tool's.
// The semantics are the plan's: time moves on to a step's time (bringing in the facts due by
// then, unconditional rules firing at their ticks), and the rule fires there on one of its
// matches: the one whose actions are the step's, or the first in agenda order when the step
// gives none.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "detail/compiled_rules.h"
#include "fas/time.h"

namespace fas {

struct ReplayStep {
  Time time;
  RuleId rule;
  std::optional<std::vector<std::vector<Value>>> actions;  // none: any match of the rule
};

struct ReplayResult {
  enum class Failure { None, TimeGoesBack, NotEnabled, NoSuchAction, GoalUnmet };
  Failure failure = Failure::None;
  std::size_t failed = 0;  // the step that failed (NotEnabled, NoSuchAction, TimeGoesBack)
  // Each step fired: its actions and duration as the rules give them.
  struct Fired {
    Time time;
    std::vector<std::vector<Value>> actions;
    Time duration;
  };
  std::vector<Fired> fired;
  // NoSuchAction: the actions the rule's matches emit at that time.
  std::vector<std::vector<std::vector<Value>>> offered;
  Time makespan;  // when the goal came to hold (else: where the replay stopped)
  std::vector<std::pair<Time, std::vector<Value>>> pending;  // the delayed list there, by due time
  // The state list where the replay stopped (at the failed step, or once the steps are done and
  // their facts in), for explain.
  std::vector<std::vector<Value>> facts;

  [[nodiscard]] bool ok() const { return failure == Failure::None; }
};

// Throws RunError when a rule's right-hand side cannot be computed. `settle`: once the steps are
// done, let time run until the goal holds or nothing is due (else stop at the last step).
ReplayResult replay_schedule(const CompiledRules& rs, std::span<const ReplayStep> steps, bool settle = true);

}  // namespace fas
