// The state list of seed 000: a set of ground facts. Each distinct tuple is one fact (asserting
// it again changes nothing); each fact has a time tag, the order in which facts entered, which
// the agenda uses for recency. Ids and storage of removed facts are reused, so memory stays flat
// under churn; a held fact's (a search's erase, Keep::Entry) are its own until it is revived.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "detail/array_pool.h"
#include "detail/hash.h"
#include "detail/id.h"
#include "detail/value.h"

namespace fas {

using FactId = Id<struct FactTag>;

class WorkingMemory {
 public:
  struct Insert {
    FactId id;
    bool inserted;  // false: the fact was already there
    // It was held (erase's Keep::Entry): it is back under its id, its fields where they were (an
    // insert_stored's offset is left to the caller, as for a fact already there).
    bool revived = false;
  };

  // What erase() keeps of the fact. Nothing: its id and the place of its fields are free.
  // Fields: its fields stay where they are (offset(id) says where), the caller's to
  // insert_stored again or release. Entry: the fact is held: out of the state (not alive, not
  // found), its id, its fields and its index entry kept, so that an insert of the same fields
  // (insert or insert_stored) or the undo (revive) brings it back under the same id, its fields
  // where they lie. What a search erases: the undo, or a later firing that adds the fact again,
  // brings it back, and a matcher may keep it in its memories meanwhile (NativeMatcher). A held
  // fact is revived only.
  enum class Keep : std::uint8_t { Nothing, Fields, Entry };

  // Adds the fact `fields` (at least one field), or revives the held fact with these fields. `tag`
  // gives it a time tag of the caller's; 0 takes the next tag. `known`: the fact's hashes, when
  // the caller has them (fact_hash(fields)); else they are computed.
  Insert insert(std::span<const Value> fields, std::uint64_t tag = 0, const FactHash* known = nullptr);
  // An empty working memory takes `values` as its fields' pool, facts laid out in it (a data
  // file's, FactList::take_values), to be inserted by insert_stored without a copy.
  void adopt_fields(std::vector<Value> values) { values_.adopt(std::move(values)); }
  // Fields kept in the pool for a fact not in the state (yet, or any more): the delayed list's,
  // and a search's erased facts, which its undo puts back where they lie. store() copies them in
  // and gives their offset (fields not already in this pool), release() frees the place.
  std::uint32_t store(std::span<const Value> fields) { return values_.put(fields); }
  void release(std::uint32_t offset, std::uint16_t arity) { values_.free(offset, arity); }
  // The `arity` fields at `offset` in the pool (stored, adopted, or a fact's).
  [[nodiscard]] std::span<const Value> stored(std::uint32_t offset, std::uint16_t arity) const { return values_.get(offset, arity); }
  // insert() of the `arity` fields at `offset` in the pool (their hashes `known`), without a
  // copy: an inserted fact takes the place as its own; a fact already there leaves it to the
  // caller.
  Insert insert_stored(std::uint32_t offset, std::uint16_t arity, const FactHash& known, std::uint64_t tag = 0);
  // Whether adopt_fields would take a pool (nothing stored yet).
  [[nodiscard]] bool can_adopt() const { return values_.empty(); }
  // A held fact back under its id and `tag` (an undone erase); false when `id` is not held.
  bool revive(FactId id, std::uint64_t tag);
  // Removes a fact that is there, keeping what `keep` says; returns false (and changes nothing)
  // for one that is not.
  bool erase(FactId id, Keep keep = Keep::Nothing);

  // Room for `facts` facts of `values` fields in all without growing (a data file's facts).
  void reserve(std::size_t facts, std::size_t values);
  // Starts bringing the index entry an insert of a fact with hash `main` probes first into the
  // cache, so that its miss overlaps other work (the next facts' hashing, a firing's deletes).
  void prefetch(std::uint64_t main) const {
    if (!index_.empty()) __builtin_prefetch(&index_[main & (index_.size() - 1)]);
  }

  [[nodiscard]] FactId find(std::span<const Value> fields) const;
  [[nodiscard]] bool alive(FactId id) const {
    return id.index() < facts_.size() && facts_[id.index()].alive;
  }
  [[nodiscard]] std::span<const Value> fields(FactId id) const {
    const Record& r = facts_[id.index()];
    return values_.get(r.offset, r.arity);
  }
  [[nodiscard]] std::uint64_t tag(FactId id) const { return facts_[id.index()].tag; }
  // Where the fact's fields are in the pool, and where the pool starts (until it grows: a store
  // or insert may move it).
  [[nodiscard]] std::uint32_t offset(FactId id) const { return facts_[id.index()].offset; }
  [[nodiscard]] const Value* pool() const { return values_.data(); }
  // fact_hash(fields(id)), kept since the fact came in.
  [[nodiscard]] FactHash hashes(FactId id) const { return {facts_[id.index()].hash, facts_[id.index()].alt}; }
  [[nodiscard]] std::size_t size() const { return live_; }
  // Ids below this bound may name facts; alive() says which do.
  [[nodiscard]] std::size_t id_bound() const { return facts_.size(); }
  // The live facts in the order they entered (by time tag).
  [[nodiscard]] std::vector<FactId> by_tag() const;

 private:
  struct Record {
    std::uint32_t offset = 0;
    std::uint32_t slot = 0;  // its entry in index_: erase() writes there without a probe
    std::uint64_t tag = 0;
    std::uint64_t hash = 0, alt = 0;
    std::uint16_t arity = 0;
    bool alive = false;
    bool held = false;  // erased with Keep::Entry: its id, fields and index entry its own still
  };

  static std::uint64_t hash_of(std::span<const Value> fields);
  // insert()'s work for fields whose main hash is `h` (both hashes `known`, when given): stored
  // at `offset` in the pool, or copied there (kPut).
  static constexpr std::uint32_t kPut = 0xFFFFFFFFu;
  Insert add(std::span<const Value> fields, std::uint64_t tag, std::uint64_t h, const FactHash* known, std::uint32_t offset);
  std::size_t probe(std::span<const Value> fields, std::uint64_t h) const;
  // erase()'s work for a fact not held: its index entry a tombstone, its id (and, Keep::Nothing,
  // its fields' place) free.
  [[gnu::noinline]] void let_go(FactId id, Keep keep);
  void unhold(Record& r, std::uint64_t tag);
  // A fact's time tag: `tag`, or the next one when 0 (the next after the largest given).
  std::uint64_t stamp(std::uint64_t tag);
  void grow_index(std::size_t live);  // rebuilt for `live` facts at most half full

  std::vector<Record> facts_;
  FieldPool values_{Value::integer(0)};
  std::vector<FactId> free_ids_;
  // Open addressing with linear probing, at most 3/4 full with tombstones: hash high half |
  // fact id + 1 (0 empty); a held fact's entry stays
  std::vector<std::uint64_t> index_;
  std::size_t index_used_ = 0;        // live entries and tombstones
  std::size_t live_ = 0;
  std::size_t held_ = 0;
  std::uint64_t next_tag_ = 1;
};

}  // namespace fas
