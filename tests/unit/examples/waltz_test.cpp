// Waltz on the benchmark's drawing: every line labelled the same both ways and plotted, the
// junctions classified as make_3_junction classifies them.
#include <doctest/doctest.h>

#include <map>

#include "compile_rule_set.h"
#include "engine/chain_session.h"
#include "test_support.h"

using namespace fas;

TEST_CASE("Waltz labels the benchmark's drawing") {
  auto rs = std::make_shared<const CompiledRules>(
      test::compile_files({"examples/waltz/waltz.fas", "examples/waltz/data/waltz_1.fas"}));
  ChainSession s(rs);
  while (s.step()) {
  }
  CHECK(s.goal_holds());
  auto text = [&](const Value& v) { return std::string(rs->symbols.text(v.as_symbol())); };
  std::map<std::pair<std::int64_t, std::int64_t>, std::string> label;
  std::map<std::string, int> junctions, labels;
  for (FactId f : s.facts().by_tag()) {
    auto x = s.facts().fields(f);
    std::string head = text(x[0]);
    if (head == "edge") {
      CHECK(text(x[5]) == "yes");  // plotted
      label[{x[1].as_int(), x[2].as_int()}] = text(x[4]);
      ++labels[text(x[4])];
    }
    if (head == "junction") ++junctions[text(x[1])];
    CHECK(head != "line");
  }
  REQUIRE(label.size() == 36);  // 18 lines, both ways
  for (auto& [ends, l] : label) CHECK(label.at({ends.second, ends.first}) == l);
  CHECK(labels == std::map<std::string, int>{{"B", 12}, {"minus", 6}, {"plus", 18}});
  CHECK(junctions == std::map<std::string, int>{{"L", 3}, {"arrow", 6}, {"fork", 4}});
}
