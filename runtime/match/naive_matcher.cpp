#include "match/naive_matcher.h"

#include <algorithm>

#include "match/eval.h"

namespace fas {

NaiveMatcher::NaiveMatcher(const CompiledRules& rs) : rs_(rs), chains_(rs.nodes.size()) {
  for (std::size_t i = 0; i < rs.nodes.size(); ++i) {
    if (rs.nodes[i].kind != NodeKind::Terminal) continue;
    std::vector<NodeId> chain;
    for (NodeId n = rs.nodes[i].parent; n.valid() && rs.node(n).kind != NodeKind::Root; n = rs.node(n).parent)
      chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    chains_[i] = std::move(chain);
  }
}

template <class F>
void NaiveMatcher::matches(const WorkingMemory& wm, NodeId terminal, F&& on_match) const {
  const auto& chain = chains_[terminal.index()];
  std::vector<FactId> facts(chain.size());
  auto accepts = [&](const BetaNode& n, FactId f, std::size_t level) {
    std::span<const Value> fields = wm.fields(f);
    const AlphaNode& a = rs_.alpha(n.alpha);
    if (fields.size() != a.arity) return false;
    for (const ConstTest& t : a.consts)
      if (!(fields[t.field] == t.value)) return false;
    for (const SameTest& t : a.sames)
      if (!(fields[t.a] == fields[t.b])) return false;
    for (const JoinTest& t : n.tests)
      if (!(wm.fields(facts[t.left.level])[t.left.field] == fields[t.right_field])) return false;
    facts[level] = f;
    auto at = [&](std::uint16_t l) { return facts[l]; };
    for (ExprId e : n.filters)
      if (!holds(rs_.exprs, wm, e, at)) return false;
    return true;
  };
  auto step = [&](auto& self, std::size_t level) -> void {
    if (level == chain.size()) {
      on_match(std::span<const FactId>(facts));
      return;
    }
    const BetaNode& n = rs_.node(chain[level]);
    if (n.kind == NodeKind::Negative) {
      for (std::size_t id = 0; id < wm.id_bound(); ++id)
        if (wm.alive(FactId::from_index(id)) && accepts(n, FactId::from_index(id), level)) return;
      facts[level] = FactId();
      self(self, level + 1);
      return;
    }
    for (std::size_t id = 0; id < wm.id_bound(); ++id)
      if (wm.alive(FactId::from_index(id)) && accepts(n, FactId::from_index(id), level)) self(self, level + 1);
  };
  step(step, 0);
}

std::vector<Activation> NaiveMatcher::activations(const WorkingMemory& wm, bool periodic) const {
  std::vector<Activation> out;
  for (std::size_t r = 0; r < rs_.rules.size(); ++r) {
    const Rule& rule = rs_.rules[r];
    if (!rule.terminal.valid() || rule.unconditional != periodic) continue;
    matches(wm, rule.terminal, [&](std::span<const FactId> facts) {
      out.push_back(make_activation(rs_, RuleId::from_index(r), facts));
    });
  }
  std::sort(out.begin(), out.end(), [&](const Activation& a, const Activation& b) { return fires_before(a, b, wm); });
  return out;
}

std::size_t NaiveMatcher::goal_matches(const WorkingMemory& wm) const {
  if (!rs_.goal) return 0;
  std::size_t n = 0;
  matches(wm, *rs_.goal, [&](std::span<const FactId>) { ++n; });
  return n;
}

}  // namespace fas
