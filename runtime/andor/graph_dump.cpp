#include <fmt/format.h>

#include "detail/graph.h"

namespace fas::andor {

std::string dump(const Graph& g) {
  std::string out = fmt::format("graph {}: {} parts, {} subassemblies, {} operations\n", g.name,
                                g.part_count, g.nodes.size() - g.part_count - 1, g.ops.size());
  auto parts = [&](const PartSet& s) {
    std::string t;
    s.for_each([&](std::size_t p) { t += (t.empty() ? "" : " ") + g.nodes[p].name; });
    return t;
  };
  for (std::size_t i = g.part_count; i < g.nodes.size(); ++i) {
    const Node& n = g.nodes[i];
    out += fmt::format("  {} #{} {} {{ {} }}", i == g.root.index() ? "root" : "node", i, n.name, parts(n.parts));
    if (!n.made_by.empty()) {
      out += " made by";
      for (OpId o : n.made_by) out += " " + g.op(o).name;
    }
    out += "\n";
  }
  for (const Op& o : g.ops) {
    out += fmt::format("  op {} {} {} <-", o.name, o.kind, g.node(o.parent).name);
    for (NodeId c : o.children) out += " " + g.node(c).name;
    out += fmt::format(" weight {} time {}\n", o.weight, o.time.to_string());
  }
  return out;
}

}  // namespace fas::andor
