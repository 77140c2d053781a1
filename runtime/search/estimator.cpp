#include "search/estimator.h"

#include "detail/hash.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fas::search {

Estimator::Head::Head(const AlphaNode* a) {
  if (!a) return;
  arity = a->arity;
  if (!a->consts.empty()) {
    field = a->consts.front().field;
    value = a->consts.front().value;
  }
}

Estimator::Estimator(const CompiledRules& rs)
    : rs_(rs), nodes_by_name_(rs.symbols.size()), graph_by_name_(rs.symbols.size(), -1),
      heads_{Head(&rs.heuristic.held), Head(rs.heuristic.units ? &*rs.heuristic.units : nullptr)} {
  for (std::size_t gi = 0; gi < rs.graphs.size(); ++gi) {
    const andor::Graph& g = rs.graphs[gi];
    if (SymbolId sym = rs.symbols.find(g.name); sym.valid()) graph_by_name_[sym.index()] = static_cast<std::int32_t>(gi);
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
    if (g.nodes.size() <= 64) info.root_costs.resize(kRootCosts);
    graphs_.push_back(std::move(info));
  }
  reset(counts_);
  scratch_ = counts_;
  if (!zero()) memo_.resize(kMemo);
  fetch_ = Time::from_units(rs.heuristic.fetch).value_or(Time());
}

void Estimator::reset(Counts& counts) const {
  counts.clear();
  if (rs_.heuristic.unit_field) return;  // units come as their facts do
  for (std::size_t gi = 0; gi < rs_.graphs.size(); ++gi)
    counts.push_back(Product{Value::integer(0), static_cast<std::uint32_t>(gi), true, 0, 0,
                             std::vector<int>(rs_.graphs[gi].nodes.size(), 0), false, Time(), Time(), 0});
}

void Estimator::count(std::span<const Value> fields, const FactHash& hash, int delta) {
  if (zero() || !may_count(fields)) return;
  Memo& m = memo_[hash.main & (kMemo - 1)];
  if (m.known && m.main == hash.main && m.alt == hash.alt) {
    for (std::uint32_t i = 0; i < m.n; ++i) change(counts_[m.at[i].first], m.at[i].second, delta);
    return;
  }
  journal_.saved.clear();
  journal_.changes.clear();
  add_counted(counts_, fields, delta, &journal_);
  if (journal_.changes.size() > m.at.size()) return;
  m = Memo{hash.main, hash.alt, true, static_cast<std::uint32_t>(journal_.changes.size()), {}};
  for (std::size_t i = 0; i < journal_.changes.size(); ++i) m.at[i] = {journal_.changes[i].product, journal_.changes[i].node};
}

Time Estimator::after(const WorkingMemory& wm, const EvaluatedFiring& firing) {
  if (zero()) return Time();
  journal_.saved.clear();
  journal_.changes.clear();
  for (FactId d : firing.deletes) add(counts_, wm.fields(d), -1, &journal_);
  for (const auto& fields : firing.adds) add(counts_, fields, 1, &journal_);
  Time h = combine(counts_);
  // The counts back as they were (from the journal: the facts are not tested again), and the
  // caches of the products they changed.
  for (auto c = journal_.changes.rbegin(); c != journal_.changes.rend(); ++c) change(counts_[c->product], c->node, -c->delta);
  for (const Saved& s : journal_.saved) {
    const Product& p = counts_[s.product];
    p.fresh = s.fresh;
    p.work = s.work;
    p.path = s.path;
  }
  return h;
}

Estimator::Product& Estimator::product(Counts& counts, const Value& unit, std::uint32_t graph) const {
  for (Product& q : counts)
    if (q.graph == graph && q.unit == unit) return q;
  return counts.emplace_back(Product{unit, graph, false, 0, 0, std::vector<int>(rs_.graphs[graph].nodes.size(), 0), false, Time(), Time(), 0});
}

namespace {
bool passes(const AlphaNode& a, std::span<const Value> fields) {
  if (fields.size() != a.arity) return false;
  for (const ConstTest& t : a.consts)
    if (!(fields[t.field] == t.value)) return false;
  for (const SameTest& t : a.sames)
    if (!(fields[t.a] == fields[t.b])) return false;
  return true;
}
}  // namespace

void Estimator::add_counted(Counts& counts, std::span<const Value> fields, int delta, Journal* journal) const {
  const Heuristic& h = rs_.heuristic;
  auto at = [&](const Product& p) { return static_cast<std::uint32_t>(&p - counts.data()); };
  auto changing = [&](Product& p) {
    if (journal && std::none_of(journal->saved.begin(), journal->saved.end(), [&](const Saved& s) { return s.product == at(p); }))
      journal->saved.push_back({at(p), p.fresh, p.work, p.path});
    p.fresh = false;
  };
  if (h.units && passes(*h.units, fields)) {
    const Value& g = fields[h.units_graph];
    if (g.kind() == ValueKind::Symbol && g.as_symbol().index() < graph_by_name_.size())
      if (std::int32_t gi = graph_by_name_[g.as_symbol().index()]; gi >= 0) {
        Product& p = product(counts, fields[h.units_unit], static_cast<std::uint32_t>(gi));
        change(p, -1, delta);
        if (journal) journal->changes.push_back({at(p), -1, delta});
      }
  }
  if (!passes(h.held, fields)) return;
  const Value& v = fields[h.field];
  if (v.kind() != ValueKind::Symbol) return;
  std::size_t sym = v.as_symbol().index();
  if (sym >= nodes_by_name_.size()) return;
  const std::optional<std::uint16_t>& unit = rs_.heuristic.unit_field;
  for (auto [g, n] : nodes_by_name_[sym]) {
    Product* p = unit ? &product(counts, fields[*unit], g) : &counts[g];
    changing(*p);
    change(*p, static_cast<std::int32_t>(n), delta);
    if (journal) journal->changes.push_back({at(*p), static_cast<std::int32_t>(n), delta});
  }
}

Time Estimator::combine(const Counts& present) const {
  const Heuristic& h = rs_.heuristic;
  Time path, work;
  for (const Product& product : present) {
    if (!product.always && product.total <= 0 && product.registered <= 0) continue;
    if (!product.fresh) {
      std::tie(product.work, product.path) = root_cost(product);
      product.fresh = true;
    }
    // A product no op sequence can make bounds nothing.
    if (product.work.finite()) work += product.work;
    if (product.path.finite()) path = std::max(path, product.path);
  }
  return std::max(path, work.div_ceil(h.robots));
}

std::pair<Time, Time> Estimator::root_cost(const Product& product) const {
  std::size_t gi = product.graph;
  const andor::Graph& g = rs_.graphs[gi];
  auto& known = graphs_[gi].root_costs;
  GraphInfo::RootCost* slot = known.empty() ? nullptr : &known[avalanche(product.held) & (known.size() - 1)];
  if (slot && slot->valid && slot->held == product.held) return {slot->work, slot->path};
  std::vector<Time>& w = work_;
  std::vector<Time>& p = path_;
  w.assign(g.nodes.size(), Time());
  p.assign(g.nodes.size(), Time());
  for (std::size_t i : graphs_[gi].order) {
    const andor::Node& n = g.nodes[i];
    if (product.counts[i] > 0) continue;  // at a robot (or on its way): nothing more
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
  if (slot) *slot = {product.held, true, w[g.root.index()], p[g.root.index()]};
  return {w[g.root.index()], p[g.root.index()]};
}

}  // namespace fas::search
