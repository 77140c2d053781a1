// Solution trees of an AND/OR graph (seed 001, sections 4-6): a solution tree of a node is the
// node itself if it is a part, else one op making it with a solution tree of each child. Its
// cost is the sum of its ops' weights. Counting is exact for any size; listing, AO* and the
// sequences are for graphs small enough to list.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <boost/multiprecision/cpp_int.hpp>

#include "detail/graph.h"

namespace fas::andor {

using BigCount = boost::multiprecision::cpp_int;

// The ops a graph may use: all of them, or a restriction (a fixed sequence's or a precedence
// diagram's ops, seed 001 section 7).
struct OpFilter {
  std::vector<bool> allowed;  // per op; empty: every op
  [[nodiscard]] bool allows(OpId o) const { return allowed.empty() || allowed[o.index()]; }
};

// A solution tree as its ops, in the order a depth-first walk from the root meets them.
struct SolutionTree {
  std::vector<OpId> ops;
  std::int64_t cost = 0;
};

BigCount count_solution_trees(const Graph& g, NodeId node, const OpFilter& filter = {});
// Every solution tree of `node`, at most `limit` of them (in a fixed order: ops in file order).
std::vector<SolutionTree> list_solution_trees(const Graph& g, NodeId node, std::size_t limit,
                                              const OpFilter& filter = {});

struct AoStarResult {
  std::optional<std::int64_t> cost;   // none: no solution tree
  std::vector<SolutionTree> best;     // every tree of that cost (at most `limit`)
  std::size_t expansions = 0;         // nodes AO* expanded
};
// AO* (Nilsson 1980; Martelli and Montanari 1978) with the admissible estimate
// (parts - 1) * the least weight, then every tree that ties with the cost it proves.
AoStarResult best_solution_trees(const Graph& g, NodeId node, std::size_t limit, const OpFilter& filter = {});

// The assembly sequences a tree allows: every order of its ops in which each op comes after the
// ops that make its children (at most `limit`).
std::vector<std::vector<OpId>> assembly_sequences(const Graph& g, const SolutionTree& tree, std::size_t limit);

// Why `order` (op names) is no fixed sequence of `g`: a fixed sequence's ops make exactly one
// solution tree, in an order it allows. Empty when it is one.
std::string fixed_sequence_problem(const Graph& g, const std::vector<std::string>& order);

// The restriction to the named ops; an unknown name is returned in `unknown`.
OpFilter only_ops(const Graph& g, const std::vector<std::string>& names, std::vector<std::string>& unknown);

}  // namespace fas::andor
