#include "fas/solution_trees.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>

namespace fas::andor {

namespace {

// Children have fewer parts than their parent, so nodes sorted by part count are in an order
// where every child comes before its parents.
std::vector<std::size_t> bottom_up(const Graph& g) {
  std::vector<std::size_t> order(g.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return g.nodes[a].parts.count() < g.nodes[b].parts.count();
  });
  return order;
}

}  // namespace

BigCount count_solution_trees(const Graph& g, NodeId node, const OpFilter& filter) {
  std::vector<BigCount> n(g.nodes.size());
  for (std::size_t i : bottom_up(g)) {
    const Node& nd = g.nodes[i];
    if (nd.is_part) {
      n[i] = 1;
      continue;
    }
    for (OpId o : nd.made_by) {
      if (!filter.allows(o)) continue;
      BigCount product = 1;
      for (NodeId c : g.op(o).children) product *= n[c.index()];
      n[i] += product;
    }
  }
  return n[node.index()];
}

std::vector<SolutionTree> list_solution_trees(const Graph& g, NodeId node, std::size_t limit,
                                              const OpFilter& filter) {
  std::map<std::size_t, std::vector<SolutionTree>> memo;
  std::function<const std::vector<SolutionTree>&(NodeId)> trees = [&](NodeId id) -> const std::vector<SolutionTree>& {
    if (auto it = memo.find(id.index()); it != memo.end()) return it->second;
    std::vector<SolutionTree> out;
    const Node& nd = g.node(id);
    if (nd.is_part) {
      out.push_back({});
    } else {
      for (OpId o : nd.made_by) {
        if (!filter.allows(o)) continue;
        std::vector<SolutionTree> partial{{{o}, g.op(o).weight}};
        for (NodeId c : g.op(o).children) {
          const auto& sub = trees(c);
          std::vector<SolutionTree> next;
          for (const SolutionTree& p : partial)
            for (const SolutionTree& s : sub) {
              if (next.size() >= limit) break;
              SolutionTree t = p;
              t.ops.insert(t.ops.end(), s.ops.begin(), s.ops.end());
              t.cost += s.cost;
              next.push_back(std::move(t));
            }
          partial = std::move(next);
        }
        for (auto& t : partial)
          if (out.size() < limit) out.push_back(std::move(t));
      }
    }
    return memo.emplace(id.index(), std::move(out)).first->second;
  };
  return trees(node);
}

AoStarResult best_solution_trees(const Graph& g, NodeId root, std::size_t limit, const OpFilter& filter) {
  AoStarResult result;
  constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max() / 4;
  std::int64_t least = kInf;
  for (std::size_t o = 0; o < g.ops.size(); ++o)
    if (filter.allows(OpId::from_index(o))) least = std::min(least, g.ops[o].weight);
  if (least == kInf) least = 0;
  std::size_t n = g.nodes.size();
  // q: the cost estimate, exact once solved; h: (parts - 1) * least, admissible since a tree of
  // k parts has k - 1 ops.
  std::vector<std::int64_t> q(n);
  std::vector<bool> expanded(n, false), solved(n, false);
  std::vector<OpId> marked(n);
  for (std::size_t i = 0; i < n; ++i) {
    solved[i] = g.nodes[i].is_part;
    q[i] = g.nodes[i].is_part ? 0 : static_cast<std::int64_t>(g.nodes[i].parts.count() - 1) * least;
  }
  auto revise = [&](std::size_t i) {
    std::int64_t best = kInf;
    OpId best_op;
    for (OpId o : g.nodes[i].made_by) {
      if (!filter.allows(o)) continue;
      std::int64_t c = g.op(o).weight;
      for (NodeId ch : g.op(o).children) c = std::min(kInf, c + q[ch.index()]);
      if (c < best) {
        best = c;
        best_op = o;
      }
    }
    q[i] = best;
    marked[i] = best_op;
    bool all = best_op.valid();
    if (all)
      for (NodeId ch : g.op(best_op).children) all = all && solved[ch.index()];
    solved[i] = all;
  };
  // Parents of each node, for the upward revision.
  std::vector<std::vector<std::size_t>> parents(n);
  for (const Op& o : g.ops)
    for (NodeId c : o.children) parents[c.index()].push_back(o.parent.index());

  while (!solved[root.index()] && q[root.index()] < kInf) {
    // A tip of the marked partial solution: an unexpanded node, reached along marked ops.
    std::size_t tip = SIZE_MAX;
    std::vector<std::size_t> stack{root.index()};
    while (!stack.empty() && tip == SIZE_MAX) {
      std::size_t i = stack.back();
      stack.pop_back();
      if (solved[i]) continue;
      if (!expanded[i]) {
        tip = i;
        break;
      }
      if (marked[i].valid())
        for (NodeId c : g.op(marked[i]).children) stack.push_back(c.index());
    }
    if (tip == SIZE_MAX) break;
    expanded[tip] = true;
    ++result.expansions;
    revise(tip);
    // Revise the ancestors whose estimate may change, until nothing changes.
    std::vector<std::size_t> work = parents[tip];
    while (!work.empty()) {
      std::size_t i = work.back();
      work.pop_back();
      if (!expanded[i]) continue;
      std::int64_t before = q[i];
      bool was = solved[i];
      revise(i);
      if (q[i] != before || solved[i] != was) work.insert(work.end(), parents[i].begin(), parents[i].end());
    }
  }
  if (!solved[root.index()] || q[root.index()] >= kInf) return result;
  result.cost = q[root.index()];
  // The ties: every tree of the proven cost.
  for (SolutionTree& t : list_solution_trees(g, root, std::numeric_limits<std::size_t>::max() / 2, filter))
    if (t.cost == *result.cost && result.best.size() < limit) result.best.push_back(std::move(t));
  return result;
}

std::vector<std::vector<OpId>> assembly_sequences(const Graph& g, const SolutionTree& tree, std::size_t limit) {
  // An op is ready when every op making one of its children is done.
  std::vector<OpId> ops = tree.ops;
  std::map<std::size_t, OpId> maker;  // node -> the tree's op making it
  for (OpId o : ops) maker[g.op(o).parent.index()] = o;
  std::vector<std::vector<OpId>> out;
  std::vector<OpId> seq;
  std::vector<bool> done(g.ops.size(), false);
  std::function<void()> extend = [&] {
    if (out.size() >= limit) return;
    if (seq.size() == ops.size()) {
      out.push_back(seq);
      return;
    }
    for (OpId o : ops) {
      if (done[o.index()]) continue;
      bool ready = true;
      for (NodeId c : g.op(o).children)
        if (auto it = maker.find(c.index()); it != maker.end()) ready = ready && done[it->second.index()];
      if (!ready) continue;
      done[o.index()] = true;
      seq.push_back(o);
      extend();
      seq.pop_back();
      done[o.index()] = false;
    }
  };
  extend();
  return out;
}

OpFilter only_ops(const Graph& g, const std::vector<std::string>& names, std::vector<std::string>& unknown) {
  OpFilter f;
  f.allowed.assign(g.ops.size(), false);
  for (const std::string& name : names) {
    bool found = false;
    for (std::size_t o = 0; o < g.ops.size(); ++o)
      if (g.ops[o].name == name) {
        f.allowed[o] = true;
        found = true;
      }
    if (!found) unknown.push_back(name);
  }
  return f;
}

}  // namespace fas::andor

namespace fas::andor {

std::string fixed_sequence_problem(const Graph& g, const std::vector<std::string>& order) {
  std::vector<std::string> unknown;
  OpFilter f = only_ops(g, order, unknown);
  if (!unknown.empty()) return "graph " + g.name + " has no operation " + unknown.front();
  auto trees = list_solution_trees(g, g.root, 2, f);
  if (trees.size() != 1)
    return "its ops make " + std::string(trees.empty() ? "no" : "several") + " solution trees, not one";
  if (trees[0].ops.size() != order.size()) return "some of its ops are not in the solution tree they make";
  for (const auto& seq : assembly_sequences(g, trees[0], 1000000)) {
    bool same = true;
    for (std::size_t i = 0; i < seq.size() && same; ++i) same = g.op(seq[i]).name == order[i];
    if (same) return {};
  }
  return "that order makes an op before the ops that make its parts";
}

}  // namespace fas::andor
