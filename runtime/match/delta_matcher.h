// The matcher seam: what the environment tells an incremental matcher and asks of it. Behind
// it, the RETE interpreter (match/rete_matcher.h) or a rule set's generated native module
// (native/native_matcher.h); both keep the same agenda from the same deltas, so a run is the
// same run on either (docs/architecture.md, "two back ends").
#pragma once

#include <cstddef>

#include "detail/working_memory.h"

namespace fas {

class DeltaMatcher {
 public:
  DeltaMatcher() = default;
  DeltaMatcher(const DeltaMatcher&) = delete;
  DeltaMatcher& operator=(const DeltaMatcher&) = delete;
  virtual ~DeltaMatcher() = default;

  // Call after wm.insert(...) made a new fact.
  virtual void on_insert(FactId f) = 0;
  // Call before wm.erase(f): the fact's fields are read while its matches are undone.
  virtual void on_erase(FactId f) = 0;
  // The matches of the goal's conditions that hold now.
  [[nodiscard]] virtual std::size_t goal_matches() const = 0;
};

}  // namespace fas
