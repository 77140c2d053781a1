// The parallel search through native modules: each thread's environment creates its own
// instance of the module's matcher, and the module's tables are shared read-only. Seeded random
// cells (robots and jobs, and assembly cells with an estimate, Sort and Commute), each compiled to
// a module, must give the interpreter's schedules: serially node for node, and in parallel the
// same makespans and proofs, with the module recomputing its joins at each node (the default)
// and keeping its matches. Run with ThreadSanitizer in CI, the modules built with it too
// (scripts/test.sh, FASC_SANITIZE=thread sets FASC_NATIVE_CXXFLAGS).
#include <doctest/doctest.h>

#include <random>

#include "detail/search.h"
#include "runtime/native/native_batch.h"
#include "runtime/search/random_cells.h"
#include "test_support.h"

using namespace fas;

TEST_CASE("threads: the parallel search through native modules gives the interpreter's schedules") {
  std::vector<CompiledRules> rules;
  std::vector<Time> optimum;  // of the assembly cells (the reference search's), else none
  const test::Seeds seeds = test::Seeds::from_environment();
  for (unsigned seed : seeds.of(12)) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(test::random_cell(rng, seed % 4 == 0 ? 1 : 0, seed % 3 == 0));
    REQUIRE(rs);
    rules.push_back(std::move(*rs));
    optimum.push_back(Time::infinity());
  }
  for (unsigned seed : seeds.of(12))
    if (std::optional<test::AssemblyCase> cell = test::assembly_case(seed)) {
      rules.push_back(std::move(cell->rules));
      optimum.push_back(cell->optimum);
    }
  if (!seeds.campaign()) REQUIRE(rules.size() >= 20);
  std::vector<CompiledRules> interpreted = rules;
  test::NativeBatch b = test::build_native_batch(std::move(rules), "cell");
  for (std::size_t i = 0; i < b.rules.size(); ++i) {
    const CompiledRules& native = b.rules[i];
    const CompiledRules& plain = interpreted[i];
    REQUIRE(native.native);
    CAPTURE(i);
    SearchOptions o = optimum[i].finite() ? SearchOptions{} : test::enhancements(0b1111);
    o.threads = 1;
    SearchResult want = plan_schedule(plain, o);
    for (MatchKind match : {MatchKind::Recompute, MatchKind::Incremental}) {
      CAPTURE(static_cast<int>(match));
      o.match = match;
      o.threads = 1;
      SearchResult serial = plan_schedule(native, o);
      REQUIRE(serial.found == want.found);
      CHECK(serial.makespan == want.makespan);
      CHECK(serial.stats.expanded == want.stats.expanded);
      CHECK(serial.schedule.size() == want.schedule.size());
      for (unsigned threads : {2u, 3u}) {
        o.threads = threads;
        o.parallel_from = 0;  // every iteration split, so that small cells exercise the threads
        SearchResult par = plan_schedule(native, o);
        CAPTURE(threads);
        REQUIRE(par.found == want.found);
        CHECK(par.proof == want.proof);
        CHECK(par.makespan == want.makespan);
        if (optimum[i].finite()) CHECK(par.makespan == optimum[i]);
        // Each thread ran its own environment, and so its own instance of the module's matcher
        // (how many nodes each expands is the scheduler's, not asserted).
        CHECK(par.stats.threads == threads);
      }
      o.parallel_from = SearchOptions{}.parallel_from;
    }
  }
}
