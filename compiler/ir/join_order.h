// The join order (issue 13): the order in which the network joins a rule's positive patterns.
// A rule's meaning does not depend on it (docs/language.md), its cost does: a partial match is
// kept for every prefix of the order, and a fact entering or leaving at one level rebuilds the
// partial matches below it. The compiler chooses it from what it knows before any run:
//   - which shapes are static (no rule adds or deletes them: the graphs' facts, a cell's
//     constants), and how many initial facts each pattern matches, with its constants;
//   - how many distinct values a field of those facts holds (the selectivity of a join on it);
//   - which variables each pattern binds, so that no pattern joins without a shared variable
//     while one that shares one is left (no cross products of partial matches);
//   - how many rules change a shape (the facts that change at every firing go last).
// Greedily: among the patterns that share a variable with those placed (any, for the first and
// when none does), the least changed first, then the one whose partial matches are fewest,
// then the written order.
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

  const sema::Program& program_;
  std::vector<double> changed_by_;  // per shape: the share of rules that add or delete its facts
  std::vector<std::vector<const sema::Fact*>> facts_;  // per shape: its initial facts
  std::vector<std::vector<double>> distinct_;          // per shape and field
};

}  // namespace fas::ir
