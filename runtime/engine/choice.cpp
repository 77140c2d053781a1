#include "engine/choice.h"

namespace fas {

std::optional<std::size_t> first_step_choice(const Environment& env, std::span<const Agenda::Handle> handles,
                                             const SearchResult& r, bool can_wait, EvaluatedFiring& scratch) {
  if (!r.found || r.schedule.empty()) return 0;
  const PlanStep& first = r.schedule.front();
  if (first.time > env.time()) {
    if (can_wait) return std::nullopt;
    return 0;
  }
  for (std::size_t i = 0; i < handles.size(); ++i) {
    const Activation& a = env.agenda().get(handles[i]);
    if (a.rule != first.rule) continue;
    env.evaluate(a, scratch);
    if (scratch.actions == first.actions) return i;
  }
  return 0;
}

}  // namespace fas
