// The agenda's two kinds against the order fires_before defines, under random adds, removals
// and retirements of hundreds of activations: the Ordered kind's stack (with entries gone from
// its middle and compacted) and tree must read as one order, the Flat kind's sort the same.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "detail/agenda.h"

using namespace fas;

namespace {

struct Live {
  Agenda::Handle ordered, flat;
  std::pair<std::uint32_t, std::vector<FactId>> key;
};

// An activation as text: its rule, then its facts (99 at a `not`).
std::string describe(const Activation& x) {
  std::string s = std::to_string(x.rule.index());
  for (FactId f : x.facts) s += " " + std::to_string(f.valid() ? f.index() : 99);
  return s;
}

std::vector<std::string> order_of(const Agenda& a) {
  std::vector<std::string> out;
  a.for_each_ordered([&](Agenda::Handle h) { out.push_back(describe(a.get(h))); });
  return out;
}

}  // namespace

TEST_CASE("the agenda's orders agree with fires_before under random changes") {
  CompiledRules rs;
  for (std::int64_t p : {1, 2, 2}) {
    Rule r;
    r.priority = p;
    r.pattern_level = {0, 1};
    rs.rules.push_back(r);
  }
  WorkingMemory wm;
  std::vector<FactId> facts;
  for (int i = 0; i < 8000; ++i) facts.push_back(wm.insert(std::vector<Value>{Value::integer(i)}).id);

  for (unsigned seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    std::mt19937 rng(seed);
    Agenda ordered(wm, Agenda::Kind::Ordered), flat(wm, Agenda::Kind::Flat);
    std::vector<Live> live, retired;
    std::set<std::pair<std::uint32_t, std::vector<FactId>>> keys;
    std::size_t newest = 0;  // mostly the newest facts so far: the stack's case
    std::size_t peak = 0;
    for (int step = 0; step < 6000; ++step) {
      // Phases of growth and of shrinking: entries go from the stack's middle until it compacts.
      unsigned op = rng() % 10;
      bool growing = (step / 1000) % 2 == 0;
      if (op < (growing ? 8u : 2u) || live.empty()) {
        RuleId rule = RuleId::from_index(rng() % 3);
        if (rng() % 4 != 0) newest = std::min<std::size_t>(newest + 1, facts.size() - 1);
        std::vector<FactId> fs = {facts[rng() % 3 == 0 ? rng() % (newest + 1) : newest], facts[rng() % (newest + 1)]};
        if (rng() % 5 == 0) fs[1] = FactId();  // a `not` level
        auto key = std::pair(rule.value, fs);
        if (!keys.insert(key).second) continue;
        Activation a = make_activation(rs, rule, fs);
        live.push_back({ordered.add(a, false), flat.add(a, false), key});
      } else {
        std::size_t i = rng() % live.size();
        Live x = live[i];
        live.erase(live.begin() + static_cast<std::ptrdiff_t>(i));
        if (op != 9) {
          ordered.remove(x.ordered);
          flat.remove(x.flat);
          keys.erase(x.key);
        } else {
          ordered.retire(x.ordered);
          flat.retire(x.flat);
          retired.push_back(x);
        }
      }
      peak = std::max(peak, live.size());
      if (step % 7 != 0) continue;
      // The reference: the live activations sorted by fires_before.
      std::vector<Agenda::Handle> want;
      for (const Live& x : live) want.push_back(x.ordered);
      std::sort(want.begin(), want.end(),
                [&](Agenda::Handle a, Agenda::Handle b) { return fires_before(ordered.get(a), ordered.get(b), wm); });
      std::vector<std::string> want_text;
      for (Agenda::Handle h : want) want_text.push_back(describe(ordered.get(h)));
      REQUIRE(ordered.size() == live.size());
      REQUIRE(order_of(ordered) == want_text);
      REQUIRE(order_of(flat) == want_text);
      if (!want.empty()) CHECK(*ordered.best() == want.front());
      else CHECK_FALSE(ordered.best());
    }
    CHECK(peak > 300);  // hundreds at once: entries gone from the stack's middle, compacted
  }
}

// Activations of one to nine facts (more than the key's six tags), drawn from a few facts in any
// order and with `not` levels: keys that fill up, that tie on their six newest tags and go on to
// fires_before, and that are built from tags coming newest first, oldest first or mixed.
TEST_CASE("the agenda orders long activations by all their tags, as fires_before does") {
  CompiledRules rs;
  for (int k = 0; k < 2; ++k) {
    Rule r;
    r.pattern_level = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    rs.rules.push_back(r);
  }
  WorkingMemory wm;
  std::vector<FactId> facts;
  for (int i = 0; i < 12; ++i) facts.push_back(wm.insert(std::vector<Value>{Value::integer(i)}).id);
  std::mt19937 rng(11);
  Agenda ordered(wm, Agenda::Kind::Ordered), flat(wm, Agenda::Kind::Flat);
  std::set<std::pair<std::uint32_t, std::vector<FactId>>> keys;
  std::vector<Agenda::Handle> handles;
  while (keys.size() < 400) {
    RuleId rule = RuleId::from_index(rng() % 2);
    std::vector<FactId> fs(1 + rng() % 9);
    for (FactId& f : fs) f = rng() % 6 == 0 ? FactId() : facts[rng() % facts.size()];
    if (!keys.insert({rule.value, fs}).second) continue;
    Activation a = make_activation(rs, rule, fs);
    handles.push_back(ordered.add(a, false));
    flat.add(a, false);
  }
  std::sort(handles.begin(), handles.end(),
            [&](Agenda::Handle a, Agenda::Handle b) { return fires_before(ordered.get(a), ordered.get(b), wm); });
  std::vector<std::string> want;
  for (Agenda::Handle h : handles) want.push_back(describe(ordered.get(h)));
  CHECK(order_of(ordered) == want);
  CHECK(order_of(flat) == want);
}
