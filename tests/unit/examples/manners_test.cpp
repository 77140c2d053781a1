// Miss Manners at small sizes: the run ends with every seat taken once, neighbours of opposite
// sex sharing a hobby.
#include <doctest/doctest.h>

#include <map>
#include <set>

#include "compile_rule_set.h"
#include "engine/chain_session.h"
#include "test_support.h"

using namespace fas;

namespace {

struct Guest {
  std::string sex;
  std::set<std::string> hobbies;
};

void check_seating(const std::string& data) {
  auto rs = std::make_shared<const CompiledRules>(
      test::compile_files({"examples/manners/manners.fas", "examples/manners/data/" + data}));
  ChainSession s(rs);
  std::map<std::string, Guest> guests;
  std::int64_t seats = 0;
  auto text = [&](const Value& v) { return std::string(rs->symbols.text(v.as_symbol())); };
  for (FactId f : s.facts().by_tag()) {
    auto fields = s.facts().fields(f);
    std::string head = text(fields[0]);
    if (head == "guest") {
      guests[text(fields[1])].sex = text(fields[2]);
      guests[text(fields[1])].hobbies.insert(text(fields[3]));
    }
    if (head == "last_seat") seats = fields[1].as_int();
  }
  std::map<std::int64_t, std::string> seated;
  int firings = 0;
  while (auto f = s.step()) {
    ++firings;
    for (const auto& a : f->actions)
      if (text(a[0]) == "seated") {
        CHECK(seated.count(a[1].as_int()) == 0);
        seated[a[1].as_int()] = text(a[2]);
      }
  }
  CHECK(s.goal_holds());
  REQUIRE(static_cast<std::int64_t>(seated.size()) == seats);
  REQUIRE(seated.begin()->first == 1);
  std::set<std::string> who;
  for (auto it = seated.begin(); it != seated.end(); ++it) {
    who.insert(it->second);
    auto next = std::next(it);
    if (next == seated.end()) break;
    CHECK(next->first == it->first + 1);
    const Guest& a = guests.at(it->second);
    const Guest& b = guests.at(next->second);
    CAPTURE(it->second);
    CAPTURE(next->second);
    CHECK(a.sex != b.sex);
    bool share = false;
    for (const auto& h : a.hobbies) share = share || b.hobbies.count(h);
    CHECK(share);
  }
  CHECK(who.size() == guests.size());  // each guest seated once
  MESSAGE(data << ": " << firings << " firings");
}

}  // namespace

TEST_CASE("Miss Manners seats 8 guests") { check_seating("manners_8.fas"); }
TEST_CASE("Miss Manners seats 16 guests") { check_seating("manners_16.fas"); }
TEST_CASE("Miss Manners seats 32 guests") { check_seating("manners_32.fas"); }
