#include <doctest/doctest.h>

#include "detail/fact_list.h"
#include "detail/working_memory.h"

using namespace fas;

TEST_CASE("the state list is a set: a fact asserted twice is one fact") {
  WorkingMemory wm;
  std::vector<Value> f{Value::integer(1), Value::integer(2)};
  auto a = wm.insert(f);
  auto b = wm.insert(f);
  CHECK(a.inserted);
  CHECK_FALSE(b.inserted);
  CHECK(a.id == b.id);
  CHECK(wm.size() == 1);
  CHECK(wm.find(f) == a.id);
}

TEST_CASE("erasing a fact that is not there is refused, not undefined") {
  WorkingMemory wm;
  auto a = wm.insert(std::vector<Value>{Value::integer(1)});
  CHECK(wm.erase(a.id));
  CHECK_FALSE(wm.erase(a.id));
  CHECK_FALSE(wm.erase(FactId(12345)));
  CHECK(wm.size() == 0);
  CHECK_FALSE(wm.find(std::vector<Value>{Value::integer(1)}).valid());
}

TEST_CASE("time tags order facts by entry, and a restored tag is kept") {
  WorkingMemory wm;
  auto a = wm.insert(std::vector<Value>{Value::integer(1)});
  auto b = wm.insert(std::vector<Value>{Value::integer(2)});
  CHECK(wm.tag(a.id) < wm.tag(b.id));
  std::uint64_t old = wm.tag(a.id);
  wm.erase(a.id);
  auto c = wm.insert(std::vector<Value>{Value::integer(1)}, old);
  CHECK(wm.tag(c.id) == old);
  CHECK(wm.by_tag().front() == c.id);
}

TEST_CASE("churn reuses ids and storage") {
  WorkingMemory wm;
  for (int i = 0; i < 100; ++i) wm.insert(std::vector<Value>{Value::integer(i), Value::integer(i)});
  std::size_t bound = wm.id_bound();
  for (int round = 0; round < 1000; ++round) {
    auto f = std::vector<Value>{Value::integer(round % 100), Value::integer(round % 100)};
    FactId id = wm.find(f);
    REQUIRE(id.valid());
    wm.erase(id);
    wm.insert(f);
  }
  CHECK(wm.id_bound() == bound);
  CHECK(wm.size() == 100);
}

TEST_CASE("facts adopted where they lie are the facts inserted by copy, a duplicate's place left unused") {
  FactList list;
  list.push_back({Value::integer(1), Value::integer(2)});
  list.push_back({Value::integer(3)});
  list.push_back({Value::integer(1), Value::integer(2)});  // a duplicate
  list.push_back({Value::integer(4), Value::integer(5), Value::integer(6)});
  std::vector<std::pair<std::uint32_t, std::uint16_t>> places;
  for (std::size_t i = 0; i < list.size(); ++i)
    places.emplace_back(static_cast<std::uint32_t>(list.begin_of(i)), static_cast<std::uint16_t>(list.end_of(i) - list.begin_of(i)));
  WorkingMemory copied, adopted;
  for (auto f : list) copied.insert(f);
  REQUIRE(adopted.can_adopt());
  adopted.adopt_fields(list.take_values());
  CHECK_FALSE(adopted.can_adopt());
  std::vector<bool> inserted;
  for (auto [offset, arity] : places) inserted.push_back(adopted.insert_stored(offset, arity, fact_hash(adopted.stored(offset, arity))).inserted);
  CHECK(inserted == std::vector<bool>{true, true, false, true});
  REQUIRE(adopted.size() == copied.size());
  for (FactId id : copied.by_tag()) {
    FactId same = adopted.find(copied.fields(id));
    REQUIRE(same.valid());
    CHECK(adopted.hashes(same).main == copied.hashes(id).main);
    CHECK(adopted.hashes(same).alt == copied.hashes(id).alt);
    CHECK(adopted.tag(same) == copied.tag(id));
  }
  // A place freed is taken again by a fact of its length.
  FactId three = adopted.find(std::vector<Value>{Value::integer(3)});
  CHECK(adopted.erase(three));
  auto seven = adopted.insert(std::vector<Value>{Value::integer(7)});
  CHECK(adopted.fields(seven.id)[0] == Value::integer(7));
  CHECK(adopted.find(std::vector<Value>{Value::integer(4), Value::integer(5), Value::integer(6)}).valid());
}

TEST_CASE("a fact erased with its fields kept comes back from where they lie, with its tag, nothing else there") {
  // What undoing a delayed fact's arrival does: erase keeping the fields (the delayed entry's
  // again), other facts in and out meanwhile (one under the freed id), then insert_stored at the
  // kept place.
  WorkingMemory wm;
  std::vector<Value> f{Value::integer(1), Value::symbol(SymbolId(3))};
  auto a = wm.insert(f);
  std::uint64_t tag = wm.tag(a.id);
  FactHash h = wm.hashes(a.id);
  std::uint32_t at = wm.offset(a.id);
  CHECK(wm.erase(a.id, WorkingMemory::Keep::Fields));
  CHECK_FALSE(wm.find(f).valid());
  auto other = wm.insert(std::vector<Value>{Value::integer(7), Value::integer(8)});
  CHECK(other.id == a.id);  // the freed id is taken: the kept place is not
  CHECK(wm.offset(other.id) != at);
  CHECK(wm.stored(at, 2)[0] == Value::integer(1));
  wm.erase(other.id);
  auto back = wm.insert_stored(at, 2, h, tag);
  REQUIRE(back.inserted);
  CHECK_FALSE(back.revived);
  CHECK(wm.offset(back.id) == at);
  CHECK(wm.tag(back.id) == tag);
  CHECK(wm.find(f) == back.id);
  CHECK(wm.size() == 1);
}

TEST_CASE("a held fact is out of the state, keeps its id, and comes back under it: by its undo or an insert of the same fields") {
  // What a search's erase does: the fact held; other facts meanwhile take other ids; an add of
  // the same fields revives it in place (a new tag), and an undo (revive) gives the old tag back.
  WorkingMemory wm;
  std::vector<Value> f{Value::integer(1), Value::symbol(SymbolId(3))};
  auto a = wm.insert(f);
  std::uint64_t tag = wm.tag(a.id);
  std::uint32_t at = wm.offset(a.id);
  CHECK(wm.erase(a.id, WorkingMemory::Keep::Entry));
  CHECK_FALSE(wm.alive(a.id));
  CHECK_FALSE(wm.find(f).valid());
  CHECK(wm.size() == 0);
  CHECK_FALSE(wm.erase(a.id));  // not there
  auto other = wm.insert(std::vector<Value>{Value::integer(7), Value::integer(8)});
  CHECK(other.id != a.id);  // a held id is not free
  CHECK_FALSE(other.revived);
  auto again = wm.insert(f);
  REQUIRE(again.inserted);
  CHECK(again.revived);
  CHECK(again.id == a.id);
  CHECK(wm.offset(a.id) == at);
  CHECK(wm.tag(a.id) > tag);
  CHECK(wm.find(f) == a.id);
  // Held again and revived by the undo, with its first tag.
  CHECK(wm.erase(a.id, WorkingMemory::Keep::Entry));
  CHECK_FALSE(wm.revive(other.id, 1));  // alive, not held
  CHECK(wm.revive(a.id, tag));
  CHECK(wm.tag(a.id) == tag);
  CHECK(wm.size() == 2);
  CHECK_FALSE(wm.revive(a.id, tag));
  // A held fact survives the index's growth, and insert_stored of its fields revives it too.
  CHECK(wm.erase(a.id, WorkingMemory::Keep::Entry));
  for (int i = 0; i < 200; ++i) wm.insert(std::vector<Value>{Value::integer(100 + i)});
  CHECK_FALSE(wm.find(f).valid());
  std::uint32_t elsewhere = wm.store(f);
  auto stored = wm.insert_stored(elsewhere, 2, fact_hash(f));
  CHECK(stored.revived);
  CHECK(stored.id == a.id);
  CHECK(wm.offset(a.id) == at);  // the caller's place is left to it
}

TEST_CASE("fields stored for a fact to come: inserted without a copy, or left to the caller when the fact is there already") {
  WorkingMemory wm;
  std::vector<Value> f{Value::integer(4), Value::integer(5)};
  std::uint32_t at = wm.store(f);
  auto in = wm.insert_stored(at, 2, fact_hash(f));
  REQUIRE(in.inserted);
  CHECK(wm.offset(in.id) == at);
  CHECK(wm.tag(in.id) == 1);
  std::uint32_t again = wm.store(f);
  auto dup = wm.insert_stored(again, 2, fact_hash(f));
  CHECK_FALSE(dup.inserted);
  CHECK(dup.id == in.id);
  wm.release(again, 2);
  std::uint32_t reused = wm.store(std::vector<Value>{Value::integer(6), Value::integer(6)});
  CHECK(reused == again);  // the released place is the next one stored
  CHECK(wm.size() == 1);
}
