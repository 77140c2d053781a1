#include "detail/working_memory.h"

#include "detail/hash.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <iterator>
#include <stdexcept>

namespace fas {

namespace {
// An index entry: the fact's id + 1 in the low half (0: empty, kTombstone: removed), the high
// half of its hash above, so a probe passes other facts without reading their records.
constexpr std::uint32_t kTombstone = 0xFFFFFFFFu;
std::uint32_t id_of(std::uint64_t e) { return static_cast<std::uint32_t>(e); }
std::uint64_t entry(std::uint32_t id_plus_1, std::uint64_t hash) { return (hash >> 32 << 32) | id_plus_1; }

bool same(std::span<const Value> a, std::span<const Value> b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}
}  // namespace

std::uint64_t WorkingMemory::hash_of(std::span<const Value> fields) { return hash_fields(fields); }

// The slot of `fields` in the index, or the empty slot where it would go.
std::size_t WorkingMemory::probe(std::span<const Value> fields, std::uint64_t h) const {
  std::size_t mask = index_.size() - 1;
  std::size_t first_free = SIZE_MAX;
  for (std::size_t i = h & mask;; i = (i + 1) & mask) {
    std::uint32_t e = id_of(index_[i]);
    if (e == 0) return first_free != SIZE_MAX ? first_free : i;
    if (e == kTombstone) {
      if (first_free == SIZE_MAX) first_free = i;
      continue;
    }
    if ((index_[i] >> 32) != (h >> 32)) continue;
    const Record& r = facts_[e - 1];
    if (r.hash == h && same(this->fields(FactId(e - 1)), fields)) return i;
  }
}

void WorkingMemory::grow_index(std::size_t live) {
  std::size_t size = std::max<std::size_t>(64, index_.size());
  while (live * 2 + 2 > size) size *= 2;  // load at most 1/2, tombstones dropped on rebuild
  index_.assign(size, 0);
  index_used_ = 0;
  for (std::size_t id = 0; id < facts_.size(); ++id) {
    if (!facts_[id].alive && !facts_[id].held) continue;
    std::size_t mask = size - 1;
    std::size_t i = facts_[id].hash & mask;
    while (index_[i] != 0) i = (i + 1) & mask;
    index_[i] = entry(static_cast<std::uint32_t>(id + 1), facts_[id].hash);
    facts_[id].slot = static_cast<std::uint32_t>(i);
    ++index_used_;
  }
}

void WorkingMemory::reserve(std::size_t facts, std::size_t values) {
  facts_.reserve(facts_.size() + facts);
  values_.reserve(values);
  if ((live_ + held_ + facts) * 2 + 2 > index_.size()) grow_index(live_ + held_ + facts);
}

FactId WorkingMemory::find(std::span<const Value> fields) const {
  if (index_.empty()) return {};
  std::size_t slot = probe(fields, hash_of(fields));
  std::uint32_t e = id_of(index_[slot]);
  return e == 0 || e == kTombstone || !facts_[e - 1].alive ? FactId() : FactId(e - 1);
}

WorkingMemory::Insert WorkingMemory::insert(std::span<const Value> fields, std::uint64_t tag, const FactHash* known) {
  assert(!fields.empty());
  return add(fields, tag, known ? known->main : hash_of(fields), known, kPut);
}

WorkingMemory::Insert WorkingMemory::insert_stored(std::uint32_t offset, std::uint16_t arity, const FactHash& known, std::uint64_t tag) {
  return add(values_.get(offset, arity), tag, known.main, &known, offset);
}

// A held fact's record alive again, with `tag` (stamp()): both revivals, an undo's and an add's.
// (Inline in each: a call from add() was 0.5% of a native search node.)
inline void WorkingMemory::unhold(Record& r, std::uint64_t tag) {
  r.tag = stamp(tag);
  r.alive = true;
  r.held = false;
  --held_;
  ++live_;
}

WorkingMemory::Insert WorkingMemory::add(std::span<const Value> fields, std::uint64_t tag, std::uint64_t h, const FactHash* known,
                                         std::uint32_t offset) {
  if ((index_used_ + 1) * 4 > index_.size() * 3) grow_index(live_ + held_);
  std::size_t slot = probe(fields, h);
  if (std::uint32_t e = id_of(index_[slot]); e != 0 && e != kTombstone) {
    if (facts_[e - 1].alive) return {FactId(e - 1), false};
    // Held: the same fields come back under the same id, where they lie.
    unhold(facts_[e - 1], tag);
    return {FactId(e - 1), true, true};
  }

  FactId id;
  if (!free_ids_.empty()) {
    id = free_ids_.back();
    free_ids_.pop_back();
  } else {
    id = FactId::from_index(facts_.size());
    facts_.emplace_back();
  }
  auto arity = static_cast<std::uint16_t>(fields.size());
  std::uint64_t alt = known ? known->alt : hash_fields_alt(fields);  // computed only for a fact that is new
  if (offset == kPut) offset = values_.put(fields);

  facts_[id.index()] = Record{offset, static_cast<std::uint32_t>(slot), stamp(tag), h, alt, arity, true};
  if (index_[slot] == 0) ++index_used_;
  index_[slot] = entry(id.value + 1, h);
  ++live_;
  return {id, true};
}

std::uint64_t WorkingMemory::stamp(std::uint64_t tag) {
  if (tag == 0) return next_tag_++;
  next_tag_ = std::max(next_tag_, tag + 1);
  return tag;
}

bool WorkingMemory::revive(FactId id, std::uint64_t tag) {
  if (id.index() >= facts_.size() || !facts_[id.index()].held) return false;
  unhold(facts_[id.index()], tag);
  return true;
}

bool WorkingMemory::erase(FactId id, Keep keep) {
  if (!alive(id)) return false;
  Record& r = facts_[id.index()];
  r.alive = false;
  --live_;
  if (keep == Keep::Entry) {
    r.held = true;
    ++held_;
    return true;
  }
  let_go(id, keep);
  return true;
}

// (Out of line: a search's erase holds, and the rest of this cost its register saves at each.)
void WorkingMemory::let_go(FactId id, Keep keep) {
  const Record& r = facts_[id.index()];
  index_[r.slot] = kTombstone;
  if (keep == Keep::Nothing) values_.free(r.offset, r.arity);
  free_ids_.push_back(id);
}

std::vector<FactId> WorkingMemory::by_tag() const {
  std::vector<FactId> out;
  out.reserve(live_);
  for (std::size_t i = 0; i < facts_.size(); ++i)
    if (facts_[i].alive) out.push_back(FactId::from_index(i));
  std::sort(out.begin(), out.end(), [&](FactId a, FactId b) { return tag(a) < tag(b); });
  return out;
}

}  // namespace fas
