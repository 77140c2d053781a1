#include "ir/join_order.h"

#include <algorithm>
#include <optional>
#include <set>
#include <tuple>

#include "detail/hash.h"

namespace fas::ir {

namespace {
constexpr double kClearGain = 4;  // a cross product this many times the mended order's matches
}  // namespace

JoinStatistics::JoinStatistics(const sema::Program& program) : program_(program) {
  std::size_t shapes = program.shapes.size();
  changed_by_.assign(shapes, 0);
  facts_.resize(shapes);
  distinct_.resize(shapes);
  for (const sema::Rule& r : program.rules) {
    std::vector<char> changes(shapes, 0);
    for (const sema::Tuple& t : r.adds)
      if (t.shape.valid()) changes[t.shape.index()] = 1;
    for (std::uint32_t d : r.deletes) changes[r.body.patterns[d].shape.index()] = 1;
    for (std::size_t s = 0; s < shapes; ++s) changed_by_[s] += changes[s];
  }
  if (!program.rules.empty())
    for (double& c : changed_by_) c /= static_cast<double>(program.rules.size());
  for (const sema::Fact& f : program.init)
    if (f.shape.valid()) facts_[f.shape.index()].push_back(&f);
  for (std::size_t s = 0; s < shapes; ++s) {
    std::size_t arity = program.shapes[s].slots.size();
    for (std::size_t i = 0; i < arity; ++i) {
      std::set<std::uint64_t> values;  // by hash: a statistic, a collision costs nothing
      for (const sema::Fact* f : facts_[s])
        if (i < f->fields.size()) values.insert(hash_value(0, f->fields[i]));
      distinct_[s].push_back(std::max<double>(1, static_cast<double>(values.size())));
    }
  }
}

double JoinStatistics::matches(const sema::Pattern& p) const {
  std::size_t n = 0;
  for (const sema::Fact* f : facts_[p.shape.index()]) {
    bool ok = f->fields.size() == p.terms.size();
    for (std::size_t i = 0; ok && i < p.terms.size(); ++i)
      if (p.terms[i].kind == sema::Term::Kind::Const) ok = f->fields[i] == p.terms[i].value;
    n += ok;
  }
  return std::max<double>(1, static_cast<double>(n));  // a shape with no initial facts: a few
}

double JoinStatistics::distinct(sema::ShapeId shape, std::size_t field) const {
  const auto& d = distinct_[shape.index()];
  return field < d.size() ? d[field] : 1;
}

std::vector<std::size_t> JoinStatistics::order(const sema::Body& body) const {
  std::vector<std::size_t> left, out;
  for (std::size_t i = 0; i < body.patterns.size(); ++i)
    if (!body.patterns[i].negated) left.push_back(i);
  std::vector<char> bound(body.vars.size(), 0);
  auto shares = [&](const sema::Pattern& p) {
    return std::any_of(p.terms.begin(), p.terms.end(),
                       [&](const sema::Term& t) { return t.kind == sema::Term::Kind::Var && bound[t.var.index()]; });
  };
  double partial = 1;  // the estimated partial matches of the patterns placed
  while (!left.empty()) {
    // The written order, unless its next pattern shares no variable with those placed and
    // matches more than one fact, while a later one shares one: then the best of those (least
    // changed, fewest partial matches, written). A cross product with one fact (a constant's
    // lookup, `(Takes load ?t)`) multiplies nothing.
    std::size_t at = 0;
    if (!out.empty() && !shares(body.patterns[left[0]]) && matches(body.patterns[left[0]]) > 1) {
      using Key = std::tuple<double, double, std::size_t>;
      std::optional<Key> best;
      std::size_t pick = 0;
      for (std::size_t k = 1; k < left.size(); ++k) {
        const sema::Pattern& p = body.patterns[left[k]];
        if (!shares(p)) continue;
        Key key{changed_by_[p.shape.index()], size_after(p, partial, bound), left[k]};
        if (!best || key < *best) {
          best = key;
          pick = k;
        }
      }
      // Only a clear gain: the estimates assume evenly spread values, which a graph's facts are
      // not (a part is the child of many more ops than a large subassembly).
      if (best && size_after(body.patterns[left[0]], partial, bound) >= kClearGain * std::get<1>(*best)) at = pick;
    }
    const sema::Pattern& chosen = body.patterns[left[at]];
    partial = size_after(chosen, partial, bound);
    for (const sema::Term& t : chosen.terms)
      if (t.kind == sema::Term::Kind::Var) bound[t.var.index()] = 1;
    out.push_back(left[at]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(at));
  }
  return out;
}

double JoinStatistics::size_after(const sema::Pattern& p, double partial, const std::vector<char>& bound) const {
  double size = partial * matches(p);
  for (std::size_t i = 0; i < p.terms.size(); ++i)
    if (p.terms[i].kind == sema::Term::Kind::Var && bound[p.terms[i].var.index()]) size /= distinct(p.shape, i);
  return std::max(size, 1.0);
}

}  // namespace fas::ir
