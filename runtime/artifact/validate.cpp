#include "artifact/validate.h"

#include <algorithm>

#include <fmt/format.h>

#include "detail/limits.h"
#include "fas/time.h"

namespace fas::artifact {

namespace {

// kMaxExprDepth (fas/limits.h): what the compiler accepts.
constexpr int kNoFact = -1;  // a `not` level: no fact to read

[[noreturn]] void fail(const std::string& why) { throw ArtifactError("invalid rule set: " + why); }

class Validator {
 public:
  explicit Validator(const CompiledRules& rs) : rs_(rs) {}

  void run() {
    exprs();
    alphas();
    nodes();
    rules();
    if (rs_.goal) {
      if (rs_.goal->index() >= rs_.nodes.size()) fail("the goal's node does not exist");
      const BetaNode& g = rs_.node(*rs_.goal);
      if (g.kind != NodeKind::Terminal || g.rule.valid()) fail("the goal's node is not a goal terminal");
    }
    for (const auto& f : rs_.init)
      if (f.empty()) fail("an initial fact has no field");
    graphs();
    const Heuristic& h = rs_.heuristic;
    if (h.kind == Heuristic::Kind::Assembly) {
      if (h.held.arity == 0 || h.field >= h.held.arity || h.robots < 1 || !(h.fetch >= 0) ||
          (h.unit_field && (*h.unit_field >= h.held.arity || *h.unit_field == h.field)) ||
          (h.op_time && !(*h.op_time >= 0)))
        fail("the heuristic's settings are out of range");
      for (const ConstTest& t : h.held.consts)
        if (t.field >= h.held.arity) fail("the heuristic's pattern reads a field past the fact's end");
      for (const SameTest& t : h.held.sames)
        if (t.a >= h.held.arity || t.b >= h.held.arity) fail("the heuristic's pattern reads a field past the fact's end");
      if (h.units) {
        const AlphaNode& u = *h.units;
        if (!h.unit_field || u.arity == 0 || h.units_unit >= u.arity || h.units_graph >= u.arity || h.units_unit == h.units_graph)
          fail("the heuristic's units pattern is out of range");
        for (const ConstTest& t : u.consts)
          if (t.field >= u.arity) fail("the heuristic's pattern reads a field past the fact's end");
        for (const SameTest& t : u.sames)
          if (t.a >= u.arity || t.b >= u.arity) fail("the heuristic's pattern reads a field past the fact's end");
      }
    }
  }

 private:
  void exprs() {
    depth_.assign(rs_.exprs.size(), 1);
    for (std::size_t i = 0; i < rs_.exprs.size(); ++i) {
      const Expr& e = rs_.exprs[i];
      int kids = operand_count(e.op);
      // Children come before their parent: no cycle can be written.
      for (ExprId c : {e.lhs, e.rhs}) {
        if (kids-- <= 0) break;
        if (c.index() >= i) fail(fmt::format("expression #{} refers forward to #{}", i, c.value));
        depth_[i] = std::max(depth_[i], depth_[c.index()] + 1);
      }
      if (depth_[i] > kMaxExprDepth) fail("an expression is nested too deeply");
    }
  }

  void alphas() {
    for (std::size_t i = 0; i < rs_.alphas.size(); ++i) {
      const AlphaNode& a = rs_.alphas[i];
      if (a.arity == 0) fail("an alpha memory of arity 0");
      for (const ConstTest& t : a.consts)
        if (t.field >= a.arity) fail("an alpha test reads a field past the fact's end");
      for (const SameTest& t : a.sames)
        if (t.a >= a.arity || t.b >= a.arity) fail("an alpha test reads a field past the fact's end");
      std::vector<NodeId> distinct = a.successors;
      std::sort(distinct.begin(), distinct.end(), [](NodeId x, NodeId y) { return x.value < y.value; });
      for (std::size_t k = 1; k < distinct.size(); ++k)
        if (distinct[k] == distinct[k - 1]) fail(fmt::format("alpha memory a{} lists a successor twice", i));
      for (NodeId s : a.successors)
        if (s.index() >= rs_.nodes.size() || rs_.node(s).alpha.value != i)
          fail(fmt::format("alpha memory a{} lists a successor that does not read it", i));
    }
  }

  // Each node's levels: the arity of the fact at each, or kNoFact at a `not`.
  void nodes() {
    if (rs_.nodes.empty() || rs_.nodes[0].kind != NodeKind::Root || rs_.nodes[0].parent.valid())
      fail("the network has no root");
    levels_.assign(rs_.nodes.size(), {});
    // Each node but the root is its parent's child exactly once: a child listed twice would get
    // every token twice (a fuzzer found it: the same activation added to the agenda twice).
    std::vector<char> listed_as_child(rs_.nodes.size(), 0);
    for (std::size_t i = 0; i < rs_.nodes.size(); ++i) {
      const BetaNode& n = rs_.nodes[i];
      for (NodeId c : n.children) {
        if (c.index() <= i || c.index() >= rs_.nodes.size() || rs_.node(c).parent.value != i)
          fail(fmt::format("node n{} lists a child that is not its own", i));
        if (listed_as_child[c.index()]++) fail(fmt::format("node n{} lists a child twice", i));
      }
      if (i == 0) {
        if (n.level != 0) fail("the root is not at level 0");
        continue;
      }
      if (n.kind == NodeKind::Root) fail("a second root");
      if (!n.parent.valid() || n.parent.index() >= i) fail(fmt::format("node n{} has no parent before it", i));
      const BetaNode& p = rs_.node(n.parent);
      if (p.kind == NodeKind::Terminal) fail("a terminal node has children");
      levels_[i] = levels_[n.parent.index()];
      if (n.kind == NodeKind::Terminal) {
        if (n.level != p.level) fail(fmt::format("terminal n{} is not at its parent's level", i));
        if (n.rule.valid() && (n.rule.index() >= rs_.rules.size() || rs_.rule(n.rule).terminal.value != i))
          fail(fmt::format("terminal n{} and its rule do not name each other", i));
        if (!n.tests.empty() || !n.filters.empty() || n.alpha.valid()) fail("a terminal node has tests");
        continue;
      }
      if (!n.alpha.valid() || n.alpha.index() >= rs_.alphas.size()) fail(fmt::format("node n{} reads no alpha memory", i));
      if (n.level != p.level + 1) fail(fmt::format("node n{} is not one level below its parent", i));
      const AlphaNode& a = rs_.alpha(n.alpha);
      bool listed = false;
      for (NodeId s : a.successors) listed = listed || s.value == i;
      if (!listed) fail(fmt::format("node n{} is not among its alpha memory's successors", i));
      levels_[i].push_back(n.kind == NodeKind::Negative ? kNoFact : a.arity);
      for (const JoinTest& t : n.tests) {
        slot(levels_[i], t.left, n.level - 1, fmt::format("a join test of n{}", i));
        if (t.right_field >= a.arity) fail(fmt::format("a join test of n{} reads a field past the fact's end", i));
      }
      // A `not`'s filters read the fact it looks for at its own level; nothing below reads it.
      std::vector<int> seen = levels_[i];
      seen.back() = a.arity;
      for (ExprId f : n.filters) expr(seen, f, n.level, fmt::format("a filter of n{}", i));
    }
    for (std::size_t i = 1; i < rs_.nodes.size(); ++i)
      if (!listed_as_child[i]) fail("a node is missing from its parent's children");
  }

  // A slot must read a level before `below` that holds a fact with that field.
  void slot(const std::vector<int>& levels, Slot s, std::size_t below, const std::string& what) const {
    if (s.level >= below || s.level >= levels.size()) fail(what + " reads a level that is not there");
    if (levels[s.level] == kNoFact) fail(what + " reads a `not` level, which has no fact");
    if (s.field >= levels[s.level]) fail(what + " reads a field past the fact's end");
  }

  void expr(const std::vector<int>& levels, ExprId id, std::size_t below, const std::string& what) const {
    if (id.index() >= rs_.exprs.size()) fail(what + " names an expression that does not exist");
    const Expr& e = rs_.expr(id);
    if (e.op == ExprOp::Slot) slot(levels, e.slot, below, what);
    if (operand_count(e.op) >= 1) expr(levels, e.lhs, below, what);
    if (operand_count(e.op) == 2) expr(levels, e.rhs, below, what);
  }

  void rules() {
    for (std::size_t i = 0; i < rs_.rules.size(); ++i) {
      const Rule& r = rs_.rules[i];
      std::string what = "rule " + r.name;
      if (r.negated_level.size() != r.levels) fail(what + ": its levels do not add up");
      for (auto l : r.pattern_level)
        if (l >= r.levels) fail(what + ": a pattern on a level that is not there");
      if (!r.terminal.valid()) continue;  // it never fires: nothing of it is evaluated
      if (r.terminal.index() >= rs_.nodes.size() || rs_.node(r.terminal).rule.value != i)
        fail(what + ": its terminal node is not its own");
      const auto& levels = levels_[r.terminal.index()];
      if (levels.size() != r.levels) fail(what + ": its levels do not match its conditions");
      for (std::size_t l = 0; l < levels.size(); ++l)
        if ((levels[l] == kNoFact) != r.negated_level[l]) fail(what + ": its `not` levels do not match");
      for (auto l : r.deletes)
        if (l >= r.levels || levels[l] == kNoFact) fail(what + ": it deletes a level that has no fact");
      for (const auto* ts : {&r.adds, &r.actions})
        for (const Template& t : *ts)
          for (ExprId e : t.fields) expr(levels, e, r.levels, what);
      if (r.delay.kind == Delay::Kind::Expr) expr(levels, r.delay.expr, r.levels, what);
      for (const VarInfo& v : r.vars) slot(levels, v.slot, r.levels, what);
      if (r.unconditional) {
        auto p = Time::from_units(r.period_value());
        if (!p || *p <= Time()) fail(what + ": a period that is not a positive time");
      }
      auto d = Time::from_units(r.delay.plan_value());
      if (r.delay.kind == Delay::Kind::Fixed && (!d || *d < Time())) fail(what + ": a delay that is not a time");
    }
  }

  void graphs() {
    for (const andor::Graph& g : rs_.graphs) {
      std::string what = "graph " + g.name;
      if (g.part_count > g.nodes.size() || !g.root.valid() || g.root.index() >= g.nodes.size())
        fail(what + ": its nodes do not add up");
      for (const andor::Node& n : g.nodes)
        for (andor::OpId o : n.made_by)
          if (o.index() >= g.ops.size()) fail(what + ": a node is made by an operation that does not exist");
      for (const andor::Op& op : g.ops) {
        if (!op.parent.valid() || op.parent.index() >= g.nodes.size()) fail(what + ": an operation makes nothing");
        for (andor::NodeId c : op.children)
          if (!c.valid() || c.index() >= g.nodes.size()) fail(what + ": an operation joins a node that does not exist");
      }
    }
  }

  const CompiledRules& rs_;
  std::vector<int> depth_;
  std::vector<std::vector<int>> levels_;
};

}  // namespace

void validate(const CompiledRules& rs) { Validator(rs).run(); }

}  // namespace fas::artifact
