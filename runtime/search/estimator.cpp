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
    graphs_.push_back(std::move(info));
    counts_.emplace_back(g.nodes.size(), 0);
  }
  scratch_ = counts_;
}

void Estimator::count(std::span<const Value> fields, int delta) {
  if (!zero()) add(counts_, fields, delta);
}

double Estimator::after(const WorkingMemory& wm, const EvaluatedFiring& firing) {
  if (zero()) return 0;
  for (FactId d : firing.deletes) add(counts_, wm.fields(d), -1);
  for (const auto& fields : firing.adds) add(counts_, fields, 1);
  double h = combine(counts_);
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

double Estimator::combine(const Counts& present) const {
  const Heuristic& h = rs_.heuristic;
  double path = 0, work = 0;
  std::vector<double>& w = work_;
  std::vector<double>& p = path_;
  for (std::size_t gi = 0; gi < rs_.graphs.size(); ++gi) {
    const andor::Graph& g = rs_.graphs[gi];
    w.assign(g.nodes.size(), 0);
    p.assign(g.nodes.size(), 0);
    for (std::size_t i : graphs_[gi].order) {
      const andor::Node& n = g.nodes[i];
      if (present[gi][i] > 0) continue;  // at a robot (or on its way): nothing more
      if (n.is_part) {
        w[i] = p[i] = h.fetch;
        continue;
      }
      double best_w = std::numeric_limits<double>::infinity(), best_p = best_w;
      for (andor::OpId o : n.made_by) {
        const andor::Op& op = g.op(o);
        double t = h.op_time ? *h.op_time : op.time.mean();
        double sw = t, sp = 0;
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
    if (std::isfinite(w[g.root.index()])) work += w[g.root.index()];
    if (std::isfinite(p[g.root.index()])) path = std::max(path, p[g.root.index()]);
  }
  return std::max(path, work / static_cast<double>(h.robots));
}

}  // namespace fas::search
