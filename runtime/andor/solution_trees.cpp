#include "detail/solution_trees.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>

#include <fmt/format.h>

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

namespace {

// Trees are listed by unranking: tree k of a node is op o (ops in file order, each taking as many
// indexes as it has trees) with children's trees as the digits of a mixed-radix number (the
// first child's digit the most significant). Counts saturate at `cap`; for every k < cap the
// digits come out as with exact counts (a saturated factor's true count is at least cap, so
// the digits before it are 0 either way). Nothing is enumerated that is not listed, and memory
// is the counts and the output.
class Unranker {
 public:
  Unranker(const Graph& g, const OpFilter& filter, std::uint64_t cap) : g_(g), filter_(filter), cap_(cap), n_(g.nodes.size()) {
    for (std::size_t i : bottom_up(g)) {
      const Node& nd = g.nodes[i];
      if (nd.is_part) {
        n_[i] = 1;
        continue;
      }
      for (OpId o : nd.made_by)
        if (filter.allows(o)) n_[i] = sat_add(n_[i], op_count(o));
    }
  }
  [[nodiscard]] std::uint64_t count(NodeId id) const { return n_[id.index()]; }

  // Tree k (< count(id)) of `id`, appended to `t`; iterative, with an explicit stack.
  void tree(NodeId id, std::uint64_t k, SolutionTree& t) const {
    std::vector<std::pair<NodeId, std::uint64_t>> todo{{id, k}};
    while (!todo.empty()) {
      auto [node, rank] = todo.back();
      todo.pop_back();
      const Node& nd = g_.node(node);
      if (nd.is_part) continue;
      for (OpId o : nd.made_by) {
        if (!filter_.allows(o)) continue;
        std::uint64_t c = op_count(o);
        if (rank >= c) {
          rank -= c;
          continue;
        }
        t.ops.push_back(o);
        t.cost += g_.op(o).weight;
        // Digits, least significant last: pushed in reverse so that the first child is walked first.
        const auto& ch = g_.op(o).children;
        std::vector<std::pair<NodeId, std::uint64_t>> digits(ch.size());
        for (std::size_t j = ch.size(); j-- > 0;) {
          std::uint64_t base = n_[ch[j].index()];
          digits[j] = {ch[j], rank % base};
          rank /= base;
        }
        for (std::size_t j = ch.size(); j-- > 0;) todo.push_back(digits[j]);
        break;
      }
    }
  }

 private:
  std::uint64_t sat_add(std::uint64_t a, std::uint64_t b) const { return a >= cap_ - std::min(cap_, b) ? cap_ : a + b; }
  std::uint64_t sat_mul(std::uint64_t a, std::uint64_t b) const {
    if (a == 0 || b == 0) return 0;
    return a > cap_ / b ? cap_ : std::min(cap_, a * b);
  }
  std::uint64_t op_count(OpId o) const {
    std::uint64_t c = 1;
    for (NodeId ch : g_.op(o).children) c = sat_mul(c, n_[ch.index()]);
    return c;
  }

  const Graph& g_;
  const OpFilter& filter_;
  std::uint64_t cap_;
  std::vector<std::uint64_t> n_;
};

}  // namespace

std::vector<SolutionTree> list_solution_trees(const Graph& g, NodeId node, std::size_t limit,
                                              const OpFilter& filter) {
  std::uint64_t cap = std::min<std::uint64_t>(limit, std::uint64_t{1} << 62);
  Unranker u(g, filter, cap);
  std::vector<SolutionTree> out;
  // A tree's ops in depth-first order: the unranker walks children first to last, as listed.
  for (std::uint64_t k = 0; k < std::min(cap, u.count(node)); ++k) {
    SolutionTree t;
    u.tree(node, k, t);
    out.push_back(std::move(t));
  }
  return out;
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
  // The ties: every tree of the proven cost, listed (up to `limit`) among the trees that use only
  // tight ops, those whose weight plus their children's least costs is their node's least cost.
  std::vector<std::int64_t> least_cost(n, kInf);
  for (std::size_t i : bottom_up(g)) {
    if (g.nodes[i].is_part) {
      least_cost[i] = 0;
      continue;
    }
    for (OpId o : g.nodes[i].made_by) {
      if (!filter.allows(o)) continue;
      std::int64_t c = g.op(o).weight;
      for (NodeId ch : g.op(o).children) c = std::min(kInf, c + least_cost[ch.index()]);
      least_cost[i] = std::min(least_cost[i], c);
    }
  }
  OpFilter tight;
  tight.allowed.assign(g.ops.size(), false);
  for (std::size_t o = 0; o < g.ops.size(); ++o) {
    const Op& op = g.ops[o];
    if (!filter.allows(OpId::from_index(o))) continue;
    std::int64_t c = op.weight;
    for (NodeId ch : op.children) c = std::min(kInf, c + least_cost[ch.index()]);
    tight.allowed[o] = c < kInf && c == least_cost[op.parent.index()];
  }
  result.best = list_solution_trees(g, root, limit, tight);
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
  // In order when every op comes after the ops of the tree that make its children.
  std::map<std::size_t, std::size_t> made_at;  // node -> position of the op making it
  for (std::size_t i = 0; i < order.size(); ++i)
    for (OpId o : trees[0].ops)
      if (g.op(o).name == order[i]) made_at[g.op(o).parent.index()] = i;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (OpId o : trees[0].ops)
      if (g.op(o).name == order[i])
        for (NodeId c : g.op(o).children)
          if (auto it = made_at.find(c.index()); it != made_at.end() && it->second > i)
            return fmt::format("{} (making {}) comes before {}, which makes its part {}", order[i], g.node(g.op(o).parent).name,
                               order[it->second], g.node(c).name);
  return {};
}

}  // namespace fas::andor
