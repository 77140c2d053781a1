// What firing an activation does, computed from its match before anything changes: the facts
// it deletes, the facts it adds and when, the actions it emits. Shared by the session (chain
// runs) and the search's environment.
#pragma once

#include <vector>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "fas/time.h"
#include "detail/working_memory.h"
#include "detail/fact_list.h"

namespace fas {

// Evaluating one firing after another into the same EvaluatedFiring allocates nothing once it
// has grown.
struct EvaluatedFiring {
  std::vector<FactId> deletes;  // distinct, in the rule's order
  FactList adds;     // the facts it adds (detail/fact_list.h: one array of values)
  FactList actions;  // the actions it emits, likewise
  Time delay;
  std::vector<Value> computed;  // the generated code's values, adds' then actions' (scratch)
};

// A Fixed rule's planned delay and an unconditional rule's period, as exact times. The checker
// and the .fasb validator refuse values that do not round to a time (a period to one tick at least).
Time plan_delay(const Rule& rule);
Time plan_period(const Rule& rule);

// When the adds of a firing at `now` arrive; RunError past the largest time.
Time arrival_time(const Rule& rule, Time now, Time delay);

// The first of at, at + period, at + 2 period, ... that is not before `now`.
Time first_tick_from(Time at, Time period, Time now);

// What evaluating a rule's firing reads of the rule every time, made once for a rule set (an
// environment keeps them): how many fields its adds and actions have (what the generated code
// writes), and its planned delay when it is fixed. Each was a loop or a rounding a firing, 1.5%
// of a native workstation search.
struct FiringShape {
  std::uint32_t rhs_fields = 0;
  Time plan_delay;
};
std::vector<FiringShape> firing_shapes(const CompiledRules& rs);

// Throws RunError (detail/run_error.h) when a field or the delay cannot be computed. `shape`:
// the rule's FiringShape, when the caller keeps them (else made here).
void evaluate_firing(const CompiledRules& rs, const WorkingMemory& wm, const Activation& a, EvaluatedFiring& out,
                     const FiringShape* shape = nullptr);

}  // namespace fas
