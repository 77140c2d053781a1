// The join order (issue 13): the order in which the network joins a rule's positive patterns.
// A rule's meaning does not depend on it (docs/language.md), its cost does: a partial match is
// kept for every prefix of the order, and a fact entering or leaving at one level rebuilds the
// partial matches below it. A cross product (a pattern that shares no variable with those before
// it) keeps every combination. The compiler keeps the written order (a rule file's author often
// ordered it with care: the two-robot cell's `Ready` and `Sites` last, CLIPS programs' control
// facts first) and mends only that: where the next written pattern shares no variable with those
// placed and matches more than one initial fact, while a later one shares one, the later one
// comes first, if the estimate says it keeps at least 4 times fewer partial matches. Among several, the one whose shape
// the fewest rules change (static shapes first: the graphs' facts, a cell's constants), then the
// one with the fewest estimated partial matches (the initial facts matching its constants, over
// the distinct values of each field it joins on), then the written order.
#pragma once

#include <cstddef>
#include <vector>

#include "sema/checked.h"

namespace fas::ir {

enum class JoinOrder { Optimised, Written };

// What the order is chosen from, computed once for a program.
class JoinStatistics {
 public:
  explicit JoinStatistics(const sema::Program& program);
  // The positive patterns of `body` (indices into body.patterns), in the order to join them.
  [[nodiscard]] std::vector<std::size_t> order(const sema::Body& body) const;

 private:
  [[nodiscard]] double matches(const sema::Pattern& p) const;  // initial facts matching the constants
  [[nodiscard]] double distinct(sema::ShapeId shape, std::size_t field) const;
  // The estimated partial matches once `p` is joined to `partial` ones binding `bound`.
  [[nodiscard]] double size_after(const sema::Pattern& p, double partial, const std::vector<char>& bound) const;

  const sema::Program& program_;
  std::vector<double> changed_by_;  // per shape: the share of rules that add or delete its facts
  std::vector<std::vector<const sema::Fact*>> facts_;  // per shape: its initial facts
  std::vector<std::vector<double>> distinct_;          // per shape and field
};

}  // namespace fas::ir
