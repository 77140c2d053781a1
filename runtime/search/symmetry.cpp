#include "search/symmetry.h"

#include <algorithm>

#include "network/static_facts.h"

namespace fas::search {

namespace {

void mention(std::vector<char>& named, const Value& v) {
  if ((v.kind() == ValueKind::Symbol || v.kind() == ValueKind::String) && v.as_symbol().index() < named.size())
    named[v.as_symbol().index()] = 1;
}

void mention(std::vector<char>& named, const AlphaNode& a) {
  for (const ConstTest& t : a.consts) mention(named, t.value);
}

void mention(std::vector<char>& named, const SymbolTable& symbols, const std::string& name) {
  if (SymbolId s = symbols.find(name); s.valid()) named[s.index()] = 1;
}

}  // namespace

Symmetry::Symmetry(const CompiledRules& rs) {
  // What the rule set names: a constant of any pattern, expression (tests, adds, actions,
  // delays) or the heuristic's patterns, and every name of the graphs (the estimate reads them).
  std::vector<char> named(rs.symbols.size(), 0);
  for (const AlphaNode& a : rs.alphas) mention(named, a);
  for (const Expr& e : rs.exprs)
    if (e.op == ExprOp::Const) mention(named, e.value);
  mention(named, rs.heuristic.held);
  if (rs.heuristic.units) mention(named, *rs.heuristic.units);
  for (const andor::Graph& g : rs.graphs) {
    mention(named, rs.symbols, g.name);
    for (const andor::Node& n : g.nodes) mention(named, rs.symbols, n.name);
    for (const andor::Op& o : g.ops) {
      mention(named, rs.symbols, o.name);
      mention(named, rs.symbols, o.kind);
    }
  }
  // The candidates: symbols of the initial facts the rule set does not name.
  std::vector<char> candidate(rs.symbols.size(), 0);
  std::vector<SymbolId> order;
  for (const auto& f : rs.init)
    for (std::size_t i = 1; i < f.size(); ++i)
      if (f[i].kind() == ValueKind::Symbol && !named[f[i].as_symbol().index()] && !candidate[f[i].as_symbol().index()]) {
        candidate[f[i].as_symbol().index()] = 1;
        order.push_back(f[i].as_symbol());
      }
  // A pair is interchangeable when the static facts (no rule changes them) are the same set with
  // the two swapped; the others are checked at each node.
  StaticFacts statics(rs);
  std::vector<const std::vector<Value>*> fixed;
  WorkingMemory fixed_set;  // for lookups
  for (const auto& f : rs.init)
    if (statics.is_static(f)) {
      fixed.push_back(&f);
      fixed_set.insert(f);
    }
  std::vector<Value> out;
  for (std::size_t x = 0; x < order.size(); ++x)
    for (std::size_t y = x + 1; y < order.size(); ++y) {
      SymbolId a = order[x], b = order[y];
      bool ok = true;
      for (const std::vector<Value>* f : fixed) {
        if (!mentions(*f, a, b)) continue;
        swapped(*f, a, b, out);
        if (!fixed_set.find(out).valid()) {
          ok = false;
          break;
        }
      }
      if (ok) pairs_.emplace_back(a, b);
    }
  symmetric_.assign(rs.symbols.size(), 0);
  for (auto [a, b] : pairs_) symmetric_[a.index()] = symmetric_[b.index()] = 1;
}

bool Symmetry::mentions(std::span<const Value> fields, SymbolId a, SymbolId b) const {
  for (const Value& v : fields)
    if (v.kind() == ValueKind::Symbol && (v.as_symbol() == a || v.as_symbol() == b)) return true;
  return false;
}

void Symmetry::swapped(std::span<const Value> fields, SymbolId a, SymbolId b, std::vector<Value>& out) const {
  out.assign(fields.begin(), fields.end());
  for (Value& v : out)
    if (v.kind() == ValueKind::Symbol) {
      if (v.as_symbol() == a) v = Value::symbol(b);
      else if (v.as_symbol() == b) v = Value::symbol(a);
    }
}

std::uint64_t Symmetry::prune(const Environment& env, const std::vector<Activation>& acts, std::vector<char>& skip) {
  if (pairs_.empty() || acts.size() < 2) return 0;
  const WorkingMemory& wm = env.facts();
  std::uint64_t pruned = 0;
  bool pending_read = false;
  for (auto [a, b] : pairs_) {
    // Only a pair some activation names can map one activation to another.
    bool named = false;
    for (std::size_t i = 0; i < acts.size() && !named; ++i)
      for (FactId f : acts[i].facts)
        if (f.valid() && mentions(wm.fields(f), a, b)) {
          named = true;
          break;
        }
    if (!named) continue;
    // The swap must leave the environment as it is: each fact naming a or b has its mirror,
    // on the state list and, due at the same time, on the delayed list.
    bool invariant = true;
    for (std::size_t id = 0; id < wm.id_bound() && invariant; ++id) {
      FactId f = FactId::from_index(id);
      if (!wm.alive(f) || !mentions(wm.fields(f), a, b)) continue;
      swapped(wm.fields(f), a, b, scratch_);
      invariant = wm.find(scratch_).valid();
    }
    if (!invariant) continue;
    if (!pending_read) {
      // The delayed facts naming any interchangeable symbol, into buffers kept from node to node.
      pending_n_ = 0;
      env.for_each_pending([&](Time t, std::span<const Value> fields) {
        for (const Value& v : fields)
          if (v.kind() == ValueKind::Symbol && v.as_symbol().index() < symmetric_.size() && symmetric_[v.as_symbol().index()]) {
            if (pending_n_ == pending_.size()) pending_.emplace_back();
            pending_[pending_n_].first = t;
            pending_[pending_n_].second.assign(fields.begin(), fields.end());
            ++pending_n_;
            break;
          }
      });
      pending_read = true;
    }
    for (std::size_t k = 0; k < pending_n_; ++k) {
      const auto& [t, fields] = pending_[k];
      if (!mentions(fields, a, b)) continue;
      swapped(fields, a, b, scratch_);
      bool found = false;
      for (std::size_t m = 0; m < pending_n_ && !found; ++m) found = pending_[m].first == t && pending_[m].second == scratch_;
      if (!found) {
        invariant = false;
        break;
      }
    }
    if (!invariant) continue;
    // Each activation's mirror: the same rule over the mirrored facts, level by level.
    for (std::size_t i = 0; i < acts.size(); ++i) {
      if (skip[i]) continue;
      mirror_.clear();
      bool whole = true;
      for (FactId f : acts[i].facts) {
        if (!f.valid()) {
          mirror_.push_back(f);
          continue;
        }
        swapped(wm.fields(f), a, b, scratch_);
        FactId m = wm.find(scratch_);
        if (!m.valid()) {
          whole = false;
          break;
        }
        mirror_.push_back(m);
      }
      if (!whole) continue;
      for (std::size_t j = i + 1; j < acts.size(); ++j) {
        if (skip[j] || acts[j].rule != acts[i].rule || acts[j].facts.size() != mirror_.size()) continue;
        if (std::equal(mirror_.begin(), mirror_.end(), acts[j].facts.begin())) {
          skip[j] = 1;
          ++pruned;
        }
      }
    }
  }
  return pruned;
}

}  // namespace fas::search
