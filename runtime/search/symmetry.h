// Interchangeable constants (issue 13): two symbols that the rule set never names (no rule,
// goal, heuristic or graph mentions them) and whose static facts mirror each other are
// interchangeable everywhere. Robots R1 and R2 of a cell whose rules speak of `?r` only, with the
// same sites and handling times, are such a pair. Swapping them maps every schedule to one of
// the same makespan.
//
// At a search node whose environment (state list and delayed list) a swap leaves as it is, a
// child and its mirror image under the swap lead to mirrored subtrees of equal value: only the
// first of the two is searched. This breaks the symmetry at branching: an idle robot identical to
// an idle one already tried is skipped. It needs each subtree's value to be exact, which the
// commuting reduction's sleep sets are not, so the search uses one or the other.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "engine/environment.h"

namespace fas::search {

class Symmetry {
 public:
  explicit Symmetry(const CompiledRules& rs);

  // The interchangeable pairs found (none: the reduction does nothing).
  [[nodiscard]] const std::vector<std::pair<SymbolId, SymbolId>>& pairs() const { return pairs_; }

  // Sets skip[j] for each activation j that is the mirror, under a swap leaving `env` unchanged,
  // of an earlier activation i that is not skipped. Returns how many it set.
  std::uint64_t prune(const Environment& env, const std::vector<Activation>& acts, std::vector<char>& skip);

 private:
  [[nodiscard]] bool mentions(std::span<const Value> fields, SymbolId a, SymbolId b) const;
  void swapped(std::span<const Value> fields, SymbolId a, SymbolId b, std::vector<Value>& out) const;

  std::vector<std::pair<SymbolId, SymbolId>> pairs_;
  std::vector<char> symmetric_;  // per symbol: in some pair
  std::vector<Value> scratch_;
  std::vector<std::pair<Time, std::vector<Value>>> pending_;  // the first pending_n_ are this node's
  std::size_t pending_n_ = 0;
  std::vector<FactId> facts_, mirror_;
};

}  // namespace fas::search
