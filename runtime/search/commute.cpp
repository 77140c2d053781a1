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

PortableFootprint Footprint::portable(const WorkingMemory& wm) const {
  PortableFootprint p;
  p.rule = rule;
  for (FactId f : matched) {
    auto fields = f.valid() ? wm.fields(f) : std::span<const Value>();
    p.matched.emplace_back(fields.begin(), fields.end());
  }
  for (FactId f : deleted) p.deleted.emplace_back(wm.fields(f).begin(), wm.fields(f).end());
  p.deleted_hashes.assign(deleted_hashes.begin(), deleted_hashes.end());
  p.added_now.assign(added_now.begin(), added_now.end());
  p.has_not = has_not;
  return p;
}

bool Footprint::assign(const PortableFootprint& p, const WorkingMemory& wm) {
  rule = p.rule;
  matched.clear();
  deleted.clear();
  for (const auto& fields : p.matched) {
    FactId f = fields.empty() ? FactId() : wm.find(fields);
    if (!fields.empty() && !f.valid()) return false;
    matched.push_back(f);
  }
  for (const auto& fields : p.deleted) {
    FactId f = wm.find(fields);
    if (!f.valid()) return false;
    deleted.push_back(f);
  }
  deleted_hashes.assign(p.deleted_hashes.begin(), p.deleted_hashes.end());
  added_now.assign(p.added_now.begin(), p.added_now.end());
  has_not = p.has_not;
  return true;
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
