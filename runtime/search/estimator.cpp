#include "search/estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fas::search {

Estimator::Estimator(const RuleSet& rs) : rs_(rs), nodes_by_name_(rs.symbols.size()) {
  for (std::size_t gi = 0; gi < rs.graphs.size(); ++gi) {
    const andor::Graph& g = rs.graphs[gi];
    GraphInfo info;
    info.order.resize(g.nodes.size());
    for (std::size_t i = 0; i < g.nodes.size(); ++i) info.order[i] = i;
    std::stable_sort(info.order.begin(), info.order.end(), [&](std::size_t a, std::size_t b) {
      return g.nodes[a].parts.count() < g.nodes[b].parts.count();
    });
    for (std::size_t n = 0; n < g.nodes.size(); ++n)
      if (SymbolId sym = rs.symbols.find(g.nodes[n].name); sym.valid())
        nodes_by_name_[sym.index()].emplace_back(static_cast<std::uint32_t>(gi), static_cast<std::uint32_t>(n));
    // Rounded as a rule's delay of the same value is (the estimate stays admissible).
    for (const andor::Op& op : g.ops)
      info.op_time.push_back(Time::from_units(rs.heuristic.op_time ? *rs.heuristic.op_time : op.time.mean()).value_or(Time()));
    graphs_.push_back(std::move(info));
    counts_.emplace_back(g.nodes.size(), 0);
  }
  scratch_ = counts_;
  fetch_ = Time::from_units(rs.heuristic.fetch).value_or(Time());
}

void Estimator::count(std::span<const Value> fields, int delta) {
  if (!zero()) add(counts_, fields, delta);
}

Time Estimator::after(const WorkingMemory& wm, const EvaluatedFiring& firing) {
  if (zero()) return Time();
  for (FactId d : firing.deletes) add(counts_, wm.fields(d), -1);
  for (const auto& fields : firing.adds) add(counts_, fields, 1);
  Time h = combine(counts_);
  for (const auto& fields : firing.adds) add(counts_, fields, -1);
  for (FactId d : firing.deletes) add(counts_, wm.fields(d), 1);
  return h;
}

void Estimator::add(Counts& counts, std::span<const Value> fields, int delta) const {
  const AlphaNode& a = rs_.heuristic.held;
  if (fields.size() != a.arity) return;
  for (const ConstTest& t : a.consts)
    if (!(fields[t.field] == t.value)) return;
  for (const SameTest& t : a.sames)
    if (!(fields[t.a] == fields[t.b])) return;
  const Value& v = fields[rs_.heuristic.field];
  if (v.kind() != ValueKind::Symbol) return;
  std::size_t sym = v.as_symbol().index();
  if (sym >= nodes_by_name_.size()) return;
  for (auto [g, n] : nodes_by_name_[sym]) counts[g][n] += delta;
}

Time Estimator::combine(const Counts& present) const {
  const Heuristic& h = rs_.heuristic;
  Time path, work;
  std::vector<Time>& w = work_;
  std::vector<Time>& p = path_;
  for (std::size_t gi = 0; gi < rs_.graphs.size(); ++gi) {
    const andor::Graph& g = rs_.graphs[gi];
    w.assign(g.nodes.size(), Time());
    p.assign(g.nodes.size(), Time());
    for (std::size_t i : graphs_[gi].order) {
      const andor::Node& n = g.nodes[i];
      if (present[gi][i] > 0) continue;  // at a robot (or on its way): nothing more
      if (n.is_part) {
        w[i] = p[i] = fetch_;
        continue;
      }
      Time best_w = Time::infinity(), best_p = best_w;
      for (andor::OpId o : n.made_by) {
        const andor::Op& op = g.op(o);
        Time t = graphs_[gi].op_time[o.index()];
        Time sw = t, sp;
        for (andor::NodeId c : op.children) {
          sw += w[c.index()];
          sp = std::max(sp, p[c.index()]);
        }
        best_w = std::min(best_w, sw);
        best_p = std::min(best_p, t + sp);
      }
      w[i] = best_w;
      p[i] = best_p;
    }
    // A product no op sequence can make bounds nothing.
    if (w[g.root.index()].finite()) work += w[g.root.index()];
    if (p[g.root.index()].finite()) path = std::max(path, p[g.root.index()]);
  }
  return std::max(path, work.div_ceil(h.robots));
}

}  // namespace fas::search
