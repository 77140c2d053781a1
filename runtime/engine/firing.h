// What firing an activation does, computed from its match before anything changes: the facts
// it deletes, the facts it adds and when, the actions it emits. Shared by the session (chain
// runs) and the search's environment.
#pragma once

#include <vector>

#include "fas/agenda.h"
#include "fas/rule_set.h"
#include "fas/working_memory.h"

namespace fas {

struct EvaluatedFiring {
  std::vector<FactId> deletes;               // distinct, in the rule's order
  std::vector<std::vector<Value>> adds;
  std::vector<std::vector<Value>> actions;
  double delay = 0;
  // Tuples no longer in use, kept with their capacity: evaluating one firing after another into
  // the same EvaluatedFiring allocates nothing once it has grown.
  std::vector<std::vector<Value>> spare;
};

// Throws RunError (fas/session.h) when a field or the delay cannot be computed.
void evaluate_firing(const RuleSet& rs, const WorkingMemory& wm, const Activation& a, EvaluatedFiring& out);

}  // namespace fas
