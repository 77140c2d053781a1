// Seed 001, Table 2: the operations needed to assemble the flashlight for each of the 24 orders
// in which its parts may arrive, under the three plan representations: a fixed sequence (A-B-C
// of figure 2: h13 h7 h4), a precedence diagram (figure 3's first: h13 h7 h11 h5 h4) and the
// AND/OR graph (every op). Each is the optimal schedule's makespan, one time unit an operation.
#include <doctest/doctest.h>

#include <filesystem>

#include "compile_rule_set.h"
#include "detail/search.h"
#include "test_support.h"

using namespace fas;

namespace {

struct Row {
  const char* order;
  int fixed, precedence, andor;
};

// Transcribed from the report.
constexpr Row kTable2[] = {
    {"CSRH", 9, 9, 7},   {"CSHR", 11, 11, 9}, {"CRSH", 7, 7, 7},   {"CRHS", 9, 9, 9},   {"CHSR", 11, 11, 9},
    {"CHRS", 9, 9, 9},   {"SCRH", 9, 9, 7},   {"SCHR", 11, 11, 9}, {"SRCH", 9, 7, 7},   {"SRHC", 11, 9, 7},
    {"SHCR", 11, 11, 9}, {"SHRC", 11, 9, 7},  {"RCSH", 7, 7, 7},   {"RCHS", 9, 9, 9},   {"RSCH", 9, 7, 7},
    {"RSHC", 11, 9, 7},  {"RHCS", 9, 9, 9},   {"RHSC", 11, 9, 7},  {"HCSR", 11, 11, 9}, {"HCRS", 9, 9, 9},
    {"HSCR", 11, 11, 9}, {"HSRC", 11, 9, 7},  {"HRCS", 9, 9, 9},   {"HRSC", 11, 9, 7},
};

double makespan(const std::string& order, const std::vector<std::string>& only) {
  LoadOptions options;
  options.only_ops = only;
  CompiledRules rs = test::compile_files(
      {"examples/workstation/workstation.fas", "examples/workstation/orders/" + order + ".fas"}, options);
  SearchOptions o;
  o.tt_mb = 4;
  SearchResult r = plan_schedule(rs, o);
  REQUIRE(r.found);
  CHECK(r.proven());
  return r.makespan.units();
}

}  // namespace

TEST_CASE("the workstation reproduces seed 001's Table 2: all 72 cells and the averages 9.8, 9.2, 8.0") {
  double sum[3] = {0, 0, 0};
  for (const Row& row : kTable2) {
    CAPTURE(row.order);
    double fixed = makespan(row.order, {"h13", "h7", "h4"});
    double precedence = makespan(row.order, {"h13", "h7", "h11", "h5", "h4"});
    double andor = makespan(row.order, {});
    CHECK(fixed == row.fixed);
    CHECK(precedence == row.precedence);
    CHECK(andor == row.andor);
    sum[0] += fixed;
    sum[1] += precedence;
    sum[2] += andor;
  }
  CHECK(std::round(sum[0] / 24 * 10) / 10 == doctest::Approx(9.8));
  CHECK(std::round(sum[1] / 24 * 10) / 10 == doctest::Approx(9.2));
  CHECK(std::round(sum[2] / 24 * 10) / 10 == doctest::Approx(8.0));
}
