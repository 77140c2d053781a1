// The generated matcher's support code (runtime/native/native_support.h, compiled here under the
// names a module's sources give it): an alpha memory keeps a held fact's entry behind its live
// facts (Matcher::hold), so that a scan of the memory (items()) reads the live ones only, and a
// fact coming, going, held and brought back keeps that order and every fact's place in it
// right. The random walks (native_walk_test.cpp, native_differential_test.cpp) compare whole
// searches; this follows the memories themselves through the moves they make.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

#include "fasc_native_support.h"

namespace {

std::uint32_t add_stub(void*, std::uint32_t, const std::uint32_t*) { return 0; }
void handle_stub(void*, std::uint32_t) {}

struct Memories {
  std::array<fasc_value, 16> pool{};
  const fasc_value* fields = pool.data();
  fasc_native_host host{nullptr, &fields, add_stub, handle_stub, handle_stub, handle_stub};
  fasc_native::Matcher m{host, 1, 2, 0, 0, 0, 0};
  Memories() { m.recompute(); }

  // Fact f, its one field at offset f, into the given alpha memories.
  void in(std::uint32_t f, std::initializer_list<std::uint32_t> alphas) {
    m.store(f, f);
    for (std::uint32_t a : alphas) m.alpha_add(a, f);
  }
  [[nodiscard]] std::set<std::uint32_t> live(std::uint32_t alpha) const {
    auto items = m.items(alpha);
    return {items.begin(), items.end()};
  }
};

using Set = std::set<std::uint32_t>;

}  // namespace

TEST_CASE("an alpha memory keeps held facts behind its live ones, through comings, goings and revivals") {
  Memories s;
  for (std::uint32_t f = 0; f < 5; ++f) s.in(f, {0});
  s.in(5, {0, 1});
  s.in(6, {1, 0});
  CHECK(s.live(0) == Set{0, 1, 2, 3, 4, 5, 6});
  CHECK(s.live(1) == Set{5, 6});

  // Held: out of every scan, dead, its entries kept.
  REQUIRE(s.m.holds(1));
  s.m.hold(1);
  s.m.hold(5);
  CHECK(s.live(0) == Set{0, 2, 3, 4, 6});
  CHECK(s.live(1) == Set{6});
  CHECK(s.m.dead(1));
  CHECK_FALSE(s.m.live(5));
  CHECK(s.m.held_at(5, 5));
  CHECK_FALSE(s.m.held_at(5, 9));  // its fields elsewhere: not a revival
  CHECK_FALSE(s.m.held_at(2, 2));  // live

  // A new fact goes among the live, the dead staying behind.
  s.in(7, {0});
  CHECK(s.live(0) == Set{0, 2, 3, 4, 6, 7});
  // A live fact going for good, with dead ones behind the live: they stay dead, the rest live.
  s.m.alpha_remove_all(3);
  s.m.forget(3);
  CHECK(s.live(0) == Set{0, 2, 4, 6, 7});
  CHECK(s.m.dead(1));
  CHECK(s.m.dead(5));
  // A dead fact purged (what come_new does with one back elsewhere).
  s.m.alpha_remove_all(1);
  s.m.forget(1);
  CHECK_FALSE(s.m.dead(1));
  CHECK(s.live(0) == Set{0, 2, 4, 6, 7});

  // Brought back: live in both its memories again.
  REQUIRE(s.m.held_at(5, 5));
  s.m.live_again(5);
  CHECK(s.live(0) == Set{0, 2, 4, 5, 6, 7});
  CHECK(s.live(1) == Set{5, 6});
  CHECK(s.m.live(5));

  // Every place still right: each fact goes in turn, held or for good, and the memories empty.
  for (std::uint32_t f : {6u, 0u}) s.m.hold(f);
  CHECK(s.live(0) == Set{2, 4, 5, 7});
  CHECK(s.live(1) == Set{5});
  for (std::uint32_t f : {2u, 6u, 5u, 0u, 4u, 7u}) {
    s.m.alpha_remove_all(f);
    s.m.forget(f);
  }
  CHECK(s.m.items(0).empty());
  CHECK(s.m.items(1).empty());
  for (std::uint32_t f : {0u, 2u, 4u, 5u, 6u, 7u}) CHECK_FALSE(s.m.dead(f));
}

TEST_CASE("a fact of a memory with extremes is pinned: a recomputing matcher never holds it") {
  Memories s;
  s.in(0, {0});
  s.m.pin(0);
  CHECK_FALSE(s.m.holds(0));
  s.in(1, {0});
  CHECK(s.m.holds(1));
  // A matcher that keeps its matches never holds (its log brings them back instead).
  Memories kept;
  fasc_native::Matcher plain{kept.host, 1, 1, 0, 0, 0, 0};
  plain.store(0, 0);
  plain.alpha_add(0, 0);
  CHECK_FALSE(plain.holds(0));
}
