#include "ir/join_order.h"

#include <algorithm>
#include <optional>
#include <set>
#include <tuple>

#include "detail/hash.h"

namespace fas::ir {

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
  double partial = 1;  // the estimated partial matches of the patterns placed
  while (!left.empty()) {
    using Key = std::tuple<int, double, double, std::size_t>;  // unshared, changed, size, written
    std::optional<Key> best;
    std::size_t at = 0;
    double best_size = 0;
    for (std::size_t k = 0; k < left.size(); ++k) {
      const sema::Pattern& p = body.patterns[left[k]];
      double size = partial * matches(p);
      bool shares = false;
      for (std::size_t i = 0; i < p.terms.size(); ++i) {
        const sema::Term& t = p.terms[i];
        if (t.kind == sema::Term::Kind::Var && bound[t.var.index()]) {
          shares = true;
          size /= distinct(p.shape, i);
        }
      }
      size = std::max(size, 1.0);
      Key key{out.empty() || shares ? 0 : 1, changed_by_[p.shape.index()], size, left[k]};
      if (!best || key < *best) {
        best = key;
        at = k;
        best_size = size;
      }
    }
    const sema::Pattern& chosen = body.patterns[left[at]];
    for (const sema::Term& t : chosen.terms)
      if (t.kind == sema::Term::Kind::Var) bound[t.var.index()] = 1;
    partial = best_size;
    out.push_back(left[at]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(at));
  }
  return out;
}

}  // namespace fas::ir
