// Solution trees measured in time, not weight (issue 16): a tree's total time is the sum of its
// ops' times (the work, what one robot would spend), its critical path the longest chain of ops
// from a part to the root (what any number of robots must wait for). An op's time is its
// distribution's mean, kept exactly as fas::Time. Seed 001 ranks trees by weight; trees that tie
// on weight (all 8 of a study's product at 6) may differ in either time.
#pragma once

#include <optional>
#include <vector>

#include "detail/solution_trees.h"
#include "fas/time.h"

namespace fas::andor {

enum class TreeTime { Total, Path };

// The time of op `o`: its distribution's mean (infinity if out of range, which the checker refuses).
Time op_time(const Graph& g, OpId o);
Time tree_time(const Graph& g, const SolutionTree& tree, TreeTime by);

struct TimedTrees {
  std::optional<Time> best;         // none: no solution tree
  std::vector<SolutionTree> trees;  // every tree of that time (at most `limit`), ops depth-first
};
// The least total time (or critical path) of a solution tree of `node`, by dynamic programming
// over the graph bottom-up, and the trees that have it.
TimedTrees best_trees_by_time(const Graph& g, NodeId node, TreeTime by, std::size_t limit, const OpFilter& filter = {});

}  // namespace fas::andor
