// A checked AND/OR graph (seed 001): assemblies as nodes (the parts first, then the declared
// subassemblies, then the root), operations as hyperarcs from a parent to its children.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "detail/part_set.h"
#include "detail/distribution.h"
#include "detail/id.h"

namespace fas::andor {

using NodeId = Id<struct NodeTag>;
using OpId = Id<struct OpTag>;

struct Node {
  std::string name;
  PartSet parts;
  bool is_part = false;
  std::vector<OpId> made_by;  // the ops whose parent this is, in file order
};

struct Op {
  std::string name;
  std::string kind;
  NodeId parent;
  std::vector<NodeId> children;
  std::int64_t weight = 1;
  Distribution time = Distribution::constant(1);
};

struct Graph {
  std::string name;
  std::size_t part_count = 0;  // nodes [0, part_count) are the parts
  std::vector<Node> nodes;
  std::vector<Op> ops;
  NodeId root;

  [[nodiscard]] const Node& node(NodeId id) const { return nodes[id.index()]; }
  [[nodiscard]] const Op& op(OpId id) const { return ops[id.index()]; }
};

// Deterministic text of the graph, as `fasc compile --dump=checked` shows it.
std::string dump(const Graph& graph);

}  // namespace fas::andor
