#include "search/symmetry.h"

#include <algorithm>

#include "detail/hash.h"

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

Symmetry::Symmetry(const CompiledRules& rs) : statics_(rs), symbol_count_(rs.symbols.size()) {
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
  std::vector<std::span<const Value>> fixed;
  WorkingMemory fixed_set;  // for lookups
  for (std::span<const Value> f : rs.init)
    if (statics_.is_static(f)) {
      fixed.push_back(f);
      fixed_set.insert(f);
    }
  std::vector<Value> out;
  for (std::size_t x = 0; x < order.size(); ++x)
    for (std::size_t y = x + 1; y < order.size(); ++y) {
      SymbolId a = order[x], b = order[y];
      bool ok = true;
      for (std::span<const Value> f : fixed) {
        if (!mentions(f, a, b)) continue;
        swapped(f, a, b, out);
        if (!fixed_set.find(out).valid()) {
          ok = false;
          break;
        }
      }
      if (ok) pairs_.emplace_back(a, b);
    }
  symmetric_.assign(rs.symbols.size(), 0);
  for (auto [a, b] : pairs_) symmetric_[a.index()] = symmetric_[b.index()] = 1;
  // The classes: the pairs' connected parts (swaps compose, so a part is interchangeable whole).
  class_of_.assign(rs.symbols.size(), -1);
  for (auto [a, b] : pairs_) {
    int ca = class_of_[a.index()], cb = class_of_[b.index()];
    if (ca < 0 && cb < 0) {
      class_of_[a.index()] = class_of_[b.index()] = static_cast<int>(classes_.size());
      classes_.push_back({a, b});
    } else if (ca < 0 || cb < 0) {
      int c = std::max(ca, cb);
      SymbolId n = ca < 0 ? a : b;
      class_of_[n.index()] = c;
      classes_[c].push_back(n);
    } else if (ca != cb) {
      for (SymbolId m : classes_[cb]) {
        class_of_[m.index()] = ca;
        classes_[ca].push_back(m);
      }
      classes_[cb].clear();
    }
  }
  std::erase_if(classes_, [](const std::vector<SymbolId>& c) { return c.empty(); });
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    std::sort(classes_[c].begin(), classes_[c].end(), [](SymbolId x, SymbolId y) { return x.index() < y.index(); });
    for (SymbolId m : classes_[c]) class_of_[m.index()] = static_cast<int>(c);
  }
  signature_.assign(rs.symbols.size(), 0);
  rename_.resize(rs.symbols.size());
  for (std::size_t i = 0; i < rename_.size(); ++i) rename_[i] = SymbolId::from_index(i);
}

void Symmetry::read_named(const Environment& env) {
  named_n_ = 0;
  auto add = [&](bool delayed, Time due, std::span<const Value> fields) {
    if (std::none_of(fields.begin(), fields.end(), [&](const Value& v) { return interchangeable(v); })) return;
    if (named_n_ == named_.size()) named_.emplace_back();
    Named& n = named_[named_n_++];
    n.due = due;
    n.delayed = delayed;
    n.fields.assign(fields.begin(), fields.end());
  };
  // A static fact is never erased, so its id never holds another fact: known once, skipped after.
  const WorkingMemory& wm = env.facts();
  if (static_id_.size() < wm.id_bound()) static_id_.resize(wm.id_bound(), 0);
  for (std::size_t id = 0; id < wm.id_bound(); ++id) {
    FactId f = FactId::from_index(id);
    if (static_id_[id] || !wm.alive(f)) continue;
    auto fields = wm.fields(f);
    if (statics_.is_static(fields)) static_id_[id] = 1;
    else add(false, Time(), fields);
  }
  env.for_each_pending([&](Time t, std::span<const Value> fields) { add(true, t, fields); });
}

Symmetry::Key Symmetry::canonical(const Environment& env) {
  if (classes_.empty()) return {env.hash(), env.check()};
  read_named(env);
  // Class by class, each member's signature: the sum of the hashes of its facts, the member
  // written as a marker, the members of the classes already ordered by their new names and the
  // others by their class (so that it does not depend on their names). The members are renamed
  // in the order of their signatures (ties by name) to the class in symbol order. Ordering the
  // classes in turn lets a tie in one (two robots alike but for the jobs they hold) be settled
  // by the next (the jobs, seen through the robots' new names).
  const Value self = Value::symbol(SymbolId::from_index(symbol_count_ + classes_.size()));
  bool renamed = false;
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    for (SymbolId m : classes_[c]) signature_[m.index()] = 0;
    for (std::size_t k = 0; k < named_n_; ++k) {
      const Named& n = named_[k];
      for (std::size_t i = 0; i < n.fields.size(); ++i) {
        const Value& v = n.fields[i];
        if (!interchangeable(v) || class_of_[v.as_symbol().index()] != static_cast<int>(c)) continue;
        auto before = n.fields.begin() + static_cast<std::ptrdiff_t>(i);
        if (std::find(n.fields.begin(), before, v) != before) continue;  // a member named twice counts once
        scratch_.assign(n.fields.begin(), n.fields.end());
        for (Value& w : scratch_) {
          if (w == v) w = self;
          else if (interchangeable(w)) {
            auto wc = static_cast<std::size_t>(class_of_[w.as_symbol().index()]);
            w = wc < c ? Value::symbol(rename_[w.as_symbol().index()]) : Value::symbol(SymbolId::from_index(symbol_count_ + wc));
          }
        }
        std::uint64_t h = hash_fields(scratch_);
        if (n.delayed) h = hash_combine(h, static_cast<std::uint64_t>(n.due.ticks()));
        signature_[v.as_symbol().index()] += avalanche(h);
      }
    }
    const std::vector<SymbolId>& members = classes_[c];
    sorted_.assign(members.begin(), members.end());
    std::sort(sorted_.begin(), sorted_.end(), [&](SymbolId x, SymbolId y) {
      std::uint64_t sx = signature_[x.index()], sy = signature_[y.index()];
      return sx != sy ? sx < sy : x.index() < y.index();
    });
    for (std::size_t i = 0; i < members.size(); ++i) {
      rename_[sorted_[i].index()] = members[i];
      renamed |= sorted_[i] != members[i];
    }
  }
  if (!renamed) return {env.hash(), env.check()};
  Environment::HashSums sums = env.hash_sums();
  for (std::size_t k = 0; k < named_n_; ++k) {
    const Named& n = named_[k];
    scratch_.assign(n.fields.begin(), n.fields.end());
    bool changed = false;
    for (Value& w : scratch_)
      if (interchangeable(w) && rename_[w.as_symbol().index()] != w.as_symbol()) {
        w = Value::symbol(rename_[w.as_symbol().index()]);
        changed = true;
      }
    if (!changed) continue;
    if (n.delayed) {
      sums.delayed_fact(n.due, n.fields, -1);
      sums.delayed_fact(n.due, scratch_, 1);
    } else {
      sums.fact(n.fields, -1);
      sums.fact(scratch_, 1);
    }
  }
  return {sums.hash(env.time()), sums.check(env.time())};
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
  bool read = false;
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
    if (!read) {
      read_named(env);
      read = true;
    }
    // The swap must leave the environment as it is: each fact naming a or b has its mirror, on
    // the state list and, due at the same time, on the delayed list. (The static facts mirror
    // under every pair's swap: that is how the pairs were chosen.)
    bool invariant = true;
    for (std::size_t k = 0; k < named_n_ && invariant; ++k) {
      const Named& n = named_[k];
      if (!mentions(n.fields, a, b)) continue;
      swapped(n.fields, a, b, scratch_);
      if (!n.delayed) {
        invariant = wm.find(scratch_).valid();
        continue;
      }
      invariant = false;
      for (std::size_t m = 0; m < named_n_ && !invariant; ++m)
        invariant = named_[m].delayed && named_[m].due == n.due && named_[m].fields == scratch_;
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
