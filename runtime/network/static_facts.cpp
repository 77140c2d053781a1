#include "network/static_facts.h"

#include <algorithm>

namespace fas {

namespace {

// The name a pattern's facts have (its field-0 constant), if it names one.
std::optional<Value> named(const AlphaNode& a) {
  for (const ConstTest& t : a.consts)
    if (t.field == 0) return t.value;
  return std::nullopt;
}

}  // namespace

StaticFacts::StaticFacts(const CompiledRules& rs) {
  auto changes = [&](std::optional<Value> name, std::size_t arity) {
    if (!name) any_ = true;
    else if (std::find(changed_.begin(), changed_.end(), std::pair(*name, arity)) == changed_.end())
      changed_.emplace_back(*name, arity);
  };
  for (const Rule& r : rs.rules) {
    for (const Template& t : r.adds) {
      const Expr& e = rs.expr(t.fields.at(0));
      changes(e.op == ExprOp::Const ? std::optional(e.value) : std::nullopt, t.fields.size());
    }
    // A deleted level's fact is the one its join node takes from an alpha memory.
    for (std::uint16_t level : r.deletes)
      for (NodeId n = rs.rule(RuleId::from_index(&r - rs.rules.data())).terminal; n.valid(); n = rs.node(n).parent) {
        const BetaNode& b = rs.node(n);
        if (b.kind == NodeKind::Join && b.level == level + 1) {
          changes(named(rs.alpha(b.alpha)), rs.alpha(b.alpha).arity);
          break;
        }
        if (b.kind == NodeKind::Root) break;
      }
  }
}

bool StaticFacts::is_static(std::span<const Value> fact) const {
  if (any_ || fact.empty()) return false;
  return std::find(changed_.begin(), changed_.end(), std::pair(fact[0], fact.size())) == changed_.end();
}

}  // namespace fas
