#include "detail/tree_times.h"

#include <algorithm>
#include <map>

namespace fas::andor {

Time op_time(const Graph& g, OpId o) { return Time::from_units(g.op(o).time.mean()).value_or(Time::infinity()); }

Time tree_time(const Graph& g, const SolutionTree& tree, TreeTime by) {
  Time total;
  if (by == TreeTime::Total) {
    for (OpId o : tree.ops) total += op_time(g, o);
    return total;
  }
  // Depth-first order puts an op before the ops making its children: walk it backwards, so that
  // each op's children are done when it is reached.
  std::map<std::size_t, Time> done;  // node -> when it is made, at the earliest
  for (std::size_t i = tree.ops.size(); i-- > 0;) {
    const Op& op = g.op(tree.ops[i]);
    Time ready;
    for (NodeId c : op.children)
      if (auto it = done.find(c.index()); it != done.end()) ready = std::max(ready, it->second);
    done[op.parent.index()] = ready + op_time(g, tree.ops[i]);
  }
  return tree.ops.empty() ? Time() : done[g.op(tree.ops.front()).parent.index()];
}

namespace {

class TimedBest {
 public:
  TimedBest(const Graph& g, TreeTime by, std::size_t limit, const OpFilter& filter)
      : g_(g), by_(by), limit_(limit), filter_(filter), v_(g.nodes.size(), Time::infinity()) {
    // Children have fewer parts than their parents: by part count, children come first.
    std::vector<std::size_t> order(g.nodes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return g.nodes[a].parts.count() < g.nodes[b].parts.count(); });
    for (std::size_t i : order) {
      const Node& n = g.nodes[i];
      if (n.is_part) {
        v_[i] = Time();
        continue;
      }
      for (OpId o : n.made_by)
        if (filter.allows(o)) v_[i] = std::min(v_[i], through(o));
    }
  }
  [[nodiscard]] Time value(NodeId n) const { return v_[n.index()]; }

  // The trees of `node` whose time is at most `budget` (with Total, exactly value(node)).
  std::vector<std::vector<OpId>> trees(NodeId node, Time budget) const {
    if (g_.node(node).is_part) return {{}};
    std::vector<std::vector<OpId>> out;
    for (OpId o : g_.node(node).made_by) {
      if (!filter_.allows(o) || out.size() >= limit_) continue;
      Time t = through(o);
      if (!t.finite() || t > budget) continue;
      std::vector<std::vector<OpId>> acc{{o}};
      for (NodeId c : g_.op(o).children) {
        Time child_budget = by_ == TreeTime::Total ? value(c) : budget - op_time(g_, o);
        std::vector<std::vector<OpId>> next;
        for (const auto& sub : trees(c, child_budget))
          for (const auto& a : acc) {
            if (next.size() >= limit_) break;
            next.push_back(a);
            next.back().insert(next.back().end(), sub.begin(), sub.end());
          }
        acc = std::move(next);
      }
      for (auto& a : acc)
        if (out.size() < limit_) out.push_back(std::move(a));
    }
    return out;
  }

 private:
  // The best time of `node` made by op `o`: its time after (Path) or plus (Total) its children's.
  [[nodiscard]] Time through(OpId o) const {
    Time kids;
    for (NodeId c : g_.op(o).children) kids = by_ == TreeTime::Total ? kids + value(c) : std::max(kids, value(c));
    return kids + op_time(g_, o);
  }

  const Graph& g_;
  TreeTime by_;
  std::size_t limit_;
  const OpFilter& filter_;
  std::vector<Time> v_;
};

}  // namespace

TimedTrees best_trees_by_time(const Graph& g, NodeId node, TreeTime by, std::size_t limit, const OpFilter& filter) {
  TimedBest dp(g, by, limit, filter);
  TimedTrees out;
  if (!dp.value(node).finite()) return out;
  out.best = dp.value(node);
  for (auto& ops : dp.trees(node, dp.value(node))) {
    SolutionTree t;
    for (OpId o : ops) t.cost += g.op(o).weight;
    t.ops = std::move(ops);
    out.trees.push_back(std::move(t));
  }
  return out;
}

}  // namespace fas::andor
