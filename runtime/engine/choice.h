// A decision's answer, shared by the simulator and a host's session: which enabled activation
// the best schedule's first step is, or that it starts later (wait). The step names a rule and
// its evaluated actions; the activation with both is the one.
#pragma once

#include <optional>
#include <span>

#include "detail/search.h"
#include "engine/environment.h"

namespace fas {

// `handles`: the enabled activations, in agenda order. Nothing: wait (the schedule starts later
// and something is due: `can_wait`). Else the index to fire: the first step's, or 0 (the agenda's
// best) when the search found nothing to go by.
std::optional<std::size_t> first_step_choice(const Environment& env, std::span<const Agenda::Handle> handles,
                                             const SearchResult& r, bool can_wait, EvaluatedFiring& scratch);

}  // namespace fas
