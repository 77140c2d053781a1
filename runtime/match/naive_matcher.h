// The reference matcher of seed 000 (Algorithms 1 and 2): every rule rematched against the whole
// state list, condition by condition, on every call. It reads the same compiled tests as the
// RETE network but none of its memories, so the two can be compared after every delta, and it
// is the baseline the benchmarks measure the incremental matcher against.
#pragma once

#include <vector>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "detail/working_memory.h"

namespace fas {

class NaiveMatcher {
 public:
  explicit NaiveMatcher(const CompiledRules& rs);

  // Every activation that holds in `wm`, in agenda order (unconditional rules' included when
  // `periodic` is true, else left out).
  [[nodiscard]] std::vector<Activation> activations(const WorkingMemory& wm, bool periodic = false) const;
  [[nodiscard]] std::size_t goal_matches(const WorkingMemory& wm) const;

 private:
  template <class F>
  void matches(const WorkingMemory& wm, NodeId terminal, F&& on_match) const;

  const CompiledRules& rs_;
  std::vector<std::vector<NodeId>> chains_;  // per terminal node: its conditions, root first
};

}  // namespace fas
