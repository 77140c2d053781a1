// The parallel search (search/parallel.h) against the serial one: the same makespans and proofs
// on seeded random cells, every iteration split (parallel_from 0) so that small cells exercise
// the split, the shared transposition table and the threads' stop. Run with ThreadSanitizer in
// CI (the test names say "threads": scripts/test.sh, FASC_SANITIZE=thread).
#include <doctest/doctest.h>

#include <random>

#include "detail/search.h"
#include "detail/run_error.h"
#include "random_cells.h"
#include "test_support.h"

using namespace fas;

namespace {

SearchOptions split(SearchOptions o, unsigned threads) {
  o.threads = threads;
  o.parallel_from = 0;
  return o;
}

}  // namespace

TEST_CASE("threads: the parallel search proves the serial makespans on random cells") {
  int split_cells = 0;
  for (unsigned seed = 1; seed <= 80; ++seed) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(test::random_cell(rng, seed % 4 == 0 ? 1 : 0, seed % 3 == 0));
    REQUIRE(rs);
    INFO("seed " << seed);
    for (int combo : {0b0111, 0b1111}) {
      for (bool wait : {false, true}) {
        SearchOptions o = test::enhancements(combo);
        o.wait = wait;
        o.symmetry = seed % 3 == 0;
        SearchResult serial = plan_schedule(*rs, o);
        for (unsigned threads : {2u, 3u}) {
          SearchResult par = plan_schedule(*rs, split(o, threads));
          CAPTURE(combo);
          CAPTURE(wait);
          CAPTURE(threads);
          REQUIRE(par.found == serial.found);
          CHECK(par.proof == serial.proof);
          CHECK(par.makespan == serial.makespan);
          CHECK(par.stats.threads == threads);
          split_cells += par.stats.thread_expanded.size() == threads &&
                         std::any_of(par.stats.thread_expanded.begin(), par.stats.thread_expanded.end(),
                                     [](std::uint64_t n) { return n > 0; });
          // The schedule is one: its last operation ends at the makespan at the latest.
          Time end;
          for (const PlanStep& step : par.schedule) end = std::max(end, step.time + step.duration);
          CHECK(end <= par.makespan);
          CHECK(par.schedule.empty() == serial.schedule.empty());
        }
      }
    }
  }
  // In a small tree the walk that splits it often meets the goal itself; in the rest the threads
  // searched.
  CHECK(split_cells > 60);
}

TEST_CASE("threads: random assembly cells (an estimate, Sort and Commute) against uniform-cost search") {
  int checked = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::optional<test::AssemblyCase> cell = test::assembly_case(seed);
    if (!cell) continue;
    ++checked;
    SearchResult r = plan_schedule(cell->rules, split(SearchOptions{}, 2));
    CAPTURE(seed);
    REQUIRE(r.found);
    CHECK(r.proven());
    CHECK(r.makespan == cell->optimum);
  }
  CHECK(checked >= 20);
}

TEST_CASE("threads: a budget ends every thread, and small searches stay serial") {
  CompiledRules cell = test::compile_files({"examples/two-robot-cell/instances/pump-flashlight.fas"});
  for (std::uint64_t nodes : {1, 50, 3000, 20000}) {
    SearchOptions o = split(SearchOptions{}, 2);
    o.max_nodes = nodes;
    SearchResult r = plan_schedule(cell, o);
    CAPTURE(nodes);
    CHECK_FALSE(r.proven());
    CHECK(r.stopped_by == "max-nodes");
    CHECK(r.stats.expanded + r.stats.dive_expanded <= nodes);
    CHECK(r.lower_bound <= test::units(25));
  }
  // Below parallel_from the search is the serial one, node for node.
  std::mt19937 rng(3);
  auto rs = test::compile_text(test::random_cell(rng));
  REQUIRE(rs);
  SearchOptions o;
  o.tt_mb = 1;
  SearchResult serial = plan_schedule(*rs, o);
  o.threads = 2;
  SearchResult two = plan_schedule(*rs, o);
  CHECK(two.stats.expanded == serial.stats.expanded);
  CHECK(two.schedule.size() == serial.schedule.size());
  CHECK(two.makespan == serial.makespan);
}

TEST_CASE("threads: an error in a thread's firing ends the search with that error") {
  // The divide by zero is met only below the root: in the walk that splits the tree or in a thread.
  auto rs = test::compile_text(R"(states { (A ?n:int) (B ?n:int) } init { (A 0) (A 1) (A 2) }
    rule go { pre (A ?n) delete (A ?n) add (B ?n) delay 1 }
    rule bad { pre (B ?n) ?n == 2 (B 1) (B 0) add (A 9) delay 1 / (?n - 2) }
    goal (A 9))");
  REQUIRE(rs);
  CHECK_THROWS_AS(plan_schedule(*rs, split(SearchOptions{}, 2)), RunError);
}
