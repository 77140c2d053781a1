// The port of shared/bench/cell.clp: every kit is assembled and shipped once, and every robot
// ends idle with no site left, as the CLIPS workload ends.
#include <doctest/doctest.h>

#include <set>

#include "compile_rule_set.h"
#include "engine/chain_session.h"
#include "test_support.h"

using namespace fas;

TEST_CASE("the robot cell ships every kit and leaves every robot idle") {
  auto rs = std::make_shared<const CompiledRules>(
      test::compile_files({"examples/cell-throughput/cell.fas", "examples/cell-throughput/data/cell_2_3.fas"}));
  ChainSession s(rs);
  std::set<std::int64_t> bases;
  for (FactId f : s.facts().by_tag()) {
    auto fields = s.facts().fields(f);
    if (rs->symbols.text(fields[0].as_symbol()) == "site" && rs->symbols.text(fields[3].as_symbol()) == "base")
      bases.insert(fields[4].as_int());
  }
  REQUIRE(bases.size() == 6);  // 2 robots, 3 kits each
  std::set<std::int64_t> shipped;
  int firings = 0;
  while (auto f = s.step()) {
    ++firings;
    for (const auto& a : f->actions) CHECK(shipped.insert(a[2].as_int()).second);
  }
  CHECK(firings == 2 * (1 + 4 * 3));  // cell.clp: 4 firings a kit and 1 a robot
  CHECK(shipped == bases);            // each product is shipped under its base's part number
  REQUIRE(s.facts().size() == 2);
  for (FactId f : s.facts().by_tag()) CHECK(rs->symbols.text(s.facts().fields(f)[2].as_symbol()) == "idle");
}
