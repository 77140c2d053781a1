#include "rete/build_network.h"

#include <algorithm>

namespace fas::rete {

namespace {

class Builder {
 public:
  explicit Builder(const ir::Program& p) : p_(p) {
    rs_.symbols = p.symbols;
    rs_.exprs = p.exprs;
    rs_.init = p.init;
    rs_.priority_levels = p.priority_levels;
    rs_.states = p.states;
    rs_.graphs = p.graphs;
    rs_.heuristic = p.heuristic;
    rs_.nodes.push_back(BetaNode{});  // the root, level 0
  }

  CompiledRules run() {
    for (std::size_t i = 0; i < p_.rules.size(); ++i) {
      const ir::Rule& r = p_.rules[i];
      rs_.rules.push_back(r.info);
      if (!r.never) rs_.rules.back().terminal = chain(r, RuleId::from_index(i));
    }
    if (p_.goal && !p_.goal->never) rs_.goal = chain(*p_.goal, RuleId());
    // Deepest successors first: a new fact reaches descendants before their ancestors make new
    // matches, so no match is made twice (Doorenbos 1995, section 2.4).
    for (AlphaNode& a : rs_.alphas)
      std::stable_sort(a.successors.begin(), a.successors.end(),
                       [&](NodeId x, NodeId y) { return rs_.node(x).level > rs_.node(y).level; });
    return std::move(rs_);
  }

 private:
  bool same_expr(ExprId a, ExprId b) const {
    const Expr &x = rs_.expr(a), &y = rs_.expr(b);
    if (x.op != y.op) return false;
    if (x.op == ExprOp::Const) return x.value == y.value;
    if (x.op == ExprOp::Slot) return x.slot == y.slot;
    return same_expr(x.lhs, y.lhs) && (operand_count(x.op) < 2 || same_expr(x.rhs, y.rhs));
  }

  bool same_filters(const std::vector<ExprId>& a, const std::vector<ExprId>& b) const {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!same_expr(a[i], b[i])) return false;
    return true;
  }

  AlphaId alpha(const ir::Condition& c) {
    for (std::size_t i = 0; i < rs_.alphas.size(); ++i) {
      const AlphaNode& a = rs_.alphas[i];
      if (a.arity == c.arity && a.consts == c.consts && a.sames == c.sames) return AlphaId::from_index(i);
    }
    rs_.alphas.push_back(AlphaNode{c.arity, c.consts, c.sames, {}});
    return AlphaId::from_index(rs_.alphas.size() - 1);
  }

  NodeId add_node(BetaNode n) {
    NodeId id = NodeId::from_index(rs_.nodes.size());
    NodeId parent = n.parent;
    AlphaId a = n.alpha;
    rs_.nodes.push_back(std::move(n));
    rs_.nodes[parent.index()].children.push_back(id);
    if (a.valid()) rs_.alphas[a.index()].successors.push_back(id);
    return id;
  }

  NodeId chain(const ir::Rule& r, RuleId rule) {
    NodeId cur(0);
    for (std::size_t level = 0; level < r.conditions.size(); ++level) {
      const ir::Condition& c = r.conditions[level];
      NodeKind kind = c.negated ? NodeKind::Negative : NodeKind::Join;
      AlphaId a = alpha(c);
      NodeId found;
      for (NodeId child : rs_.node(cur).children) {
        const BetaNode& n = rs_.node(child);
        if (n.kind == kind && n.alpha == a && n.tests == c.joins && same_filters(n.filters, c.filters)) {
          found = child;
          break;
        }
      }
      if (!found.valid()) {
        BetaNode n;
        n.kind = kind;
        n.parent = cur;
        n.alpha = a;
        n.level = static_cast<std::uint16_t>(level + 1);
        n.tests = c.joins;
        n.filters = c.filters;
        found = add_node(std::move(n));
      }
      cur = found;
    }
    BetaNode t;
    t.kind = NodeKind::Terminal;
    t.parent = cur;
    t.level = rs_.node(cur).level;
    t.rule = rule;
    return add_node(std::move(t));
  }

  const ir::Program& p_;
  CompiledRules rs_;
};

}  // namespace

CompiledRules build_network(const ir::Program& program) { return Builder(program).run(); }

}  // namespace fas::rete
