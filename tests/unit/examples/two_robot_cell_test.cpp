// Seed 000's two-robot cell (examples/two-robot-cell): the planned schedules are optimal (the
// makespans its README reports, with every enhancement on and off on the small instance) and
// feasible when checked on their own, outside the engine: no robot does two things at once, nor
// does the buffer (one stow or retrieve at a time), the conveyor's parts are taken in arrival
// order, and every product leaves the cell.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "detail/search.h"
#include "test_support.h"

using namespace fas;

namespace {

struct Instance {
  const char* name;
  double makespan;
  std::vector<std::string> arrivals;
  std::vector<std::string> products;
};

void check_feasible(const CompiledRules& rs, const SearchResult& r, const Instance& inst) {
  REQUIRE(r.found);
  std::map<std::string, std::vector<std::pair<double, double>>> busy;  // robot: intervals
  std::vector<std::string> taken;                                      // from the conveyor
  std::set<std::string> finished;
  std::vector<std::pair<double, double>> buffer;  // one robot at a time reaches into it
  double end = 0;
  for (const PlanStep& s : r.schedule) {
    if (rs.rule(s.rule).name == "close") {  // bookkeeping: no action, no time
      CHECK(s.actions.empty());
      CHECK(s.duration == Time());
      continue;
    }
    REQUIRE(s.actions.size() == 1);
    const auto& a = s.actions[0];
    auto text = [&](std::size_t i) { return std::string(rs.symbols.text(a.at(i).as_symbol())); };
    std::string verb = text(0);
    busy[text(1)].emplace_back(s.time.units(), (s.time + s.duration).units());
    if (verb == "pass") busy[text(2)].emplace_back(s.time.units(), (s.time + s.duration).units());
    if (verb == "stow" || verb == "retrieve") buffer.emplace_back(s.time.units(), (s.time + s.duration).units());
    if (verb == "load" || verb == "stow") taken.push_back(text(3));
    if (verb == "finish") finished.insert(text(4));
    end = std::max(end, (s.time + s.duration).units());
  }
  busy["buffer"] = buffer;
  for (auto& [robot, spans] : busy) {
    std::sort(spans.begin(), spans.end());
    for (std::size_t i = 1; i < spans.size(); ++i) {
      INFO(robot << " at " << spans[i].first);
      CHECK(spans[i].first >= spans[i - 1].second);
    }
  }
  CHECK(taken == inst.arrivals);
  CHECK(finished == std::set<std::string>(inst.products.begin(), inst.products.end()));
  CHECK(end == r.makespan.units());
}

}  // namespace

TEST_CASE("the one-product cell: optimal with every enhancement on and off, and feasible") {
  Instance inst{"flashlight", 15, {"Stick", "Handle", "Receptacle", "Cap"}, {"Flashlight"}};
  CompiledRules rs = test::compile_files({"examples/two-robot-cell/instances/flashlight.fas"});
  for (int combo = 0; combo < 16; ++combo) {
    SearchResult r = plan_schedule(rs, test::enhancements(combo));
    CAPTURE(combo);
    CHECK(r.proven());
    CHECK(r.makespan.units() == inst.makespan);
    check_feasible(rs, r, inst);
  }
}

TEST_CASE("the pump and the gearbox: 11 parts, optimal makespan 32, feasible") {
  Instance inst{"pump-gearbox",
                32,
                {"GearA", "PumpShaft", "GearCase", "Impeller", "OutputShaft", "PumpHousing", "InputShaft",
                 "PumpSeal", "GearB", "PumpCover", "GearLid"},
                {"Pump", "Gearbox"}};
  CompiledRules rs = test::compile_files({"examples/two-robot-cell/instances/pump-gearbox.fas"});
  SearchOptions o;
  o.sort = false;  // the faster setting here (examples/two-robot-cell/README.md)
  SearchResult r = plan_schedule(rs, o);
  CHECK(r.proven());
  CHECK(r.makespan.units() == inst.makespan);
  check_feasible(rs, r, inst);
}
