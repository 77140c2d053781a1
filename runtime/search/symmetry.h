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
// commuting reduction's sleep sets are not, so the search does it only with Commute off.
//
// Interchangeable pairs chain into classes (a swap of a and b and one of b and c give every
// permutation of {a, b, c}). For Cycle and Trans, a state is known by its canonical image: each
// class's members renamed in the order of their signatures (the facts and delayed facts naming
// the member, with the member written as a marker and every other interchangeable symbol as its
// class). Two states mirrored by a permutation have the same image, so the transposition table
// merges the states that differ only in which robot holds what. Any image is the state under
// some permutation, which maps schedules to schedules of the same makespan: a merge is sound even
// where ties leave the image short of canonical (a fact naming two members of one class), which
// costs merges only.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "engine/environment.h"
#include "network/static_facts.h"

namespace fas::search {

class Symmetry {
 public:
  explicit Symmetry(const CompiledRules& rs);

  // The interchangeable pairs found (none: the reduction does nothing).
  [[nodiscard]] const std::vector<std::pair<SymbolId, SymbolId>>& pairs() const { return pairs_; }

  // Sets skip[j] for each activation j that is the mirror, under a swap leaving `env` unchanged,
  // of an earlier activation i that is not skipped. Returns how many it set.
  std::uint64_t prune(const Environment& env, const std::vector<Activation>& acts, std::vector<char>& skip);

  // The environment's hash() and check() of its canonical image (the environment's own when no
  // symbol is interchangeable). Static facts are left out, as every image leaves them as they
  // are; which fact ids hold them is remembered, so one Symmetry serves one environment.
  struct Key {
    std::uint64_t hash = 0, check = 0;
  };
  Key canonical(const Environment& env);

  // The classes of interchangeable symbols, each in symbol order.
  [[nodiscard]] const std::vector<std::vector<SymbolId>>& classes() const { return classes_; }

 private:
  [[nodiscard]] bool mentions(std::span<const Value> fields, SymbolId a, SymbolId b) const;
  void swapped(std::span<const Value> fields, SymbolId a, SymbolId b, std::vector<Value>& out) const;

  // A fact or delayed fact (not static) naming an interchangeable symbol.
  struct Named {
    Time due;
    bool delayed;
    std::vector<Value> fields;
  };
  void read_named(const Environment& env);
  [[nodiscard]] bool interchangeable(const Value& v) const {
    return v.kind() == ValueKind::Symbol && v.as_symbol().index() < symbol_count_ && symmetric_[v.as_symbol().index()];
  }

  std::vector<std::pair<SymbolId, SymbolId>> pairs_;
  std::vector<char> symmetric_;  // per symbol: in some pair
  std::vector<std::vector<SymbolId>> classes_;
  std::vector<int> class_of_;  // per symbol: its class, or -1
  StaticFacts statics_;  // facts no rule changes: each class leaves them as they are
  std::size_t symbol_count_ = 0;
  std::vector<char> static_id_;  // per fact id: holds a static fact
  std::vector<Named> named_;  // the first named_n_ are the environment's last read
  std::size_t named_n_ = 0;
  std::vector<std::uint64_t> signature_;  // per symbol (of a class)
  std::vector<SymbolId> rename_;           // per symbol: its image
  std::vector<SymbolId> sorted_;
  std::vector<Value> scratch_;
  std::vector<FactId> mirror_;
};

}  // namespace fas::search
