#include "search/commute.h"

#include <algorithm>

#include "detail/hash.h"

namespace fas::search {

void Footprint::assign(const CompiledRules& rs, const WorkingMemory& wm, const Activation& a) {
  const Rule& r = rs.rule(a.rule);
  rule = a.rule;
  matched.assign(a.facts.begin(), a.facts.end());
  deleted.clear();
  deleted_hashes.clear();
  for (std::uint16_t level : r.deletes) {
    FactId f = a.facts[level];
    if (std::find(deleted.begin(), deleted.end(), f) != deleted.end()) continue;
    deleted.push_back(f);
    deleted_hashes.push_back(hash_fields(wm.fields(f)));
  }
  added_now.clear();
  has_not = std::find(r.negated_level.begin(), r.negated_level.end(), true) != r.negated_level.end();
}

void Footprint::set_adds(const EvaluatedFiring& e) {
  added_now.clear();
  if (e.delay == Time())
    for (const auto& fields : e.adds) added_now.push_back(hash_fields(fields));
}

bool Footprint::same(const Activation& a) const {
  return a.rule == rule && std::equal(matched.begin(), matched.end(), a.facts.begin(), a.facts.end());
}

namespace {

bool touches(const Footprint& writer, const Footprint& reader) {
  for (FactId d : writer.deleted) {
    if (std::find(reader.matched.begin(), reader.matched.end(), d) != reader.matched.end()) return true;
    if (std::find(reader.deleted.begin(), reader.deleted.end(), d) != reader.deleted.end()) return true;
  }
  if (writer.added_now.empty()) return false;
  if (reader.has_not) return true;
  // Equal hashes are taken as equal facts: a collision only costs a reduction, never a schedule.
  for (std::uint64_t h : writer.added_now)
    if (std::find(reader.deleted_hashes.begin(), reader.deleted_hashes.end(), h) != reader.deleted_hashes.end())
      return true;
  return false;
}

}  // namespace

bool commute(const Footprint& a, const Footprint& b) { return !touches(a, b) && !touches(b, a); }

}  // namespace fas::search
