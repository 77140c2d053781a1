// IDA*'s makespans against an independent uniform-cost search over the same environments, on
// seeded random cells, with every combination of the enhancements; and the incremental and
// naive matchers giving the same schedules and node counts.
#include <doctest/doctest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <queue>
#include <sstream>
#include <random>
#include <set>

#include <fmt/format.h>

#include "compile_rule_set.h"
#include "engine/firing.h"
#include "detail/search.h"
#include "match/naive_matcher.h"
#include "search/symmetry.h"
#include "random_cells.h"
#include "test_support.h"

using namespace fas;

using test::random_cell;
using test::uniform_cost;

TEST_CASE("IDA* finds the optimal makespan on 200 random cells, with every enhancement on and off") {
  const test::Seeds seeds = test::Seeds::from_environment();
  int solved = 0;
  for (unsigned seed : seeds.of(200)) {
    std::mt19937 rng(seed);
    std::string text = random_cell(rng);
    std::string errors;
    auto rs = test::compile_text(text, &errors);
    INFO("seed " << seed << "\n" << text << errors);
    REQUIRE(rs);
    std::optional<Time> want = uniform_cost(*rs);
    for (int combo = 0; combo < 16; ++combo) {
      SearchResult r = plan_schedule(*rs, test::enhancements(combo));
      CAPTURE(combo);
      REQUIRE(r.found == want.has_value());
      if (!want) continue;
      CHECK(r.proven());
      CHECK(r.makespan == *want);
    }
    solved += want.has_value();
  }
  if (!seeds.campaign()) CHECK(solved > 150);
}

TEST_CASE("decimal durations: IDA* proves the uniform-cost optimum, one iteration per hundredth at most") {
  // Seed 000's search over floating-point sums stalled: a bound of 22.2 met f values an ulp
  // above it for ever (shared/repro/decimal-stall). Times are exact ticks now.
  const test::Seeds seeds = test::Seeds::from_environment();
  int solved = 0;
  for (int decimals : {1, 2}) {
    for (unsigned seed : seeds.of(60)) {
      std::mt19937 rng(seed * 7919 + static_cast<unsigned>(decimals));
      std::string text = random_cell(rng, decimals);
      auto rs = test::compile_text(text);
      INFO(text);
      REQUIRE(rs);
      std::optional<Time> want = uniform_cost(*rs);
      for (int combo : {0, 15}) {
        SearchOptions o = test::enhancements(combo);
        SearchResult r = plan_schedule(*rs, o);
        CAPTURE(combo);
        REQUIRE(r.found == want.has_value());
        if (!want) continue;
        CHECK(r.proven());
        CHECK(r.makespan == *want);
        // Every f is a sum of durations, a whole number of hundredths: each iteration's bound is
        // a new one of them.
        CHECK(r.stats.iterations <= static_cast<std::uint64_t>(r.makespan.units() * 100 + 1.5));
      }
      solved += want.has_value();
    }
  }
  if (!seeds.campaign()) CHECK(solved > 100);
}

TEST_CASE("IDA* with the assembly estimate finds the optimal makespan on random assembly cells") {
  // The estimate is not zero here, so Sort reorders and the commuting reduction's bound
  // checks matter; put_back makes it inconsistent (h rises when a part leaves a robot).
  const test::Seeds seeds = test::Seeds::from_environment();
  int checked = 0;
  for (unsigned seed : seeds.of(60)) {
    std::optional<test::AssemblyCase> cell = test::assembly_case(seed);
    if (!cell) continue;
    ++checked;
    CAPTURE(seed);
    for (int combo = 0; combo < 16; ++combo) {
      SearchResult r = plan_schedule(cell->rules, test::enhancements(combo));
      CAPTURE(combo);
      REQUIRE(r.found);
      CHECK(r.proven());
      CHECK(r.makespan == cell->optimum);
    }
  }
  if (!seeds.campaign()) CHECK(checked >= 45);
}

TEST_CASE("incremental and naive matching give the same schedule and the same node counts") {
  const test::Seeds seeds = test::Seeds::from_environment();
  for (unsigned seed : seeds.of(40)) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng));
    REQUIRE(rs);
    SearchOptions inc, naive;
    inc.tt_mb = naive.tt_mb = 1;
    naive.match = MatchKind::Naive;
    SearchResult a = plan_schedule(*rs, inc), b = plan_schedule(*rs, naive);
    CAPTURE(seed);
    REQUIRE(a.found == b.found);
    CHECK(a.makespan == b.makespan);
    REQUIRE(a.schedule.size() == b.schedule.size());
    for (std::size_t i = 0; i < a.schedule.size(); ++i) {
      CHECK(a.schedule[i].rule == b.schedule[i].rule);
      CHECK(a.schedule[i].time == b.schedule[i].time);
    }
    CHECK(a.stats.expanded == b.stats.expanded);
    CHECK(a.stats.generated == b.stats.generated);
  }
}

TEST_CASE("a budget ends the whole search, the first dive included, and leaves its best schedule and bound") {
  CompiledRules cell = test::compile_files({"examples/two-robot-cell/instances/pump-flashlight.fas"});
  for (std::uint64_t nodes : {1, 2, 10, 300, 5000}) {
    SearchOptions o;
    o.max_nodes = nodes;
    SearchResult r = plan_schedule(cell, o);
    CAPTURE(nodes);
    CHECK_FALSE(r.proven());
    CHECK(r.stopped_by == "max-nodes");
    CHECK(r.stats.expanded + r.stats.dive_expanded <= nodes);
    CHECK(r.lower_bound <= test::units(25));  // the optimum (examples/two-robot-cell/README.md)
    CHECK(r.lower_bound > Time());
  }
  // On random cells the dive finds a schedule within a small budget: the answer, not proven.
  int found = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng));
    REQUIRE(rs);
    SearchOptions o;
    o.tt_mb = 1;
    SearchResult best = plan_schedule(*rs, o);
    o.max_nodes = 400;
    SearchResult r = plan_schedule(*rs, o);
    CAPTURE(seed);
    CHECK(r.stats.expanded + r.stats.dive_expanded <= 400);
    if (!best.found || !r.found) continue;
    ++found;
    CHECK(r.makespan >= best.makespan);
    CHECK(r.lower_bound <= best.makespan);
    CHECK(r.proven() == (r.makespan == best.makespan && r.lower_bound == r.makespan));
    Time end;
    for (const PlanStep& step : r.schedule) end = std::max(end, step.time + step.duration);
    CHECK(end <= r.makespan);
  }
  CHECK(found >= 20);
}

TEST_CASE("under a budget the search stops as soon as its bound reaches the dive's makespan: proven") {
  std::mt19937 rng(7);
  auto rs = test::compile_text(random_cell(rng));
  REQUIRE(rs);
  SearchResult free = plan_schedule(*rs, SearchOptions{});
  REQUIRE(free.proven());
  SearchOptions o;
  o.max_nodes = 1000000;
  SearchResult r = plan_schedule(*rs, o);
  CHECK(r.proven());
  CHECK(r.stopped_by.empty());
  CHECK(r.makespan == free.makespan);
  CHECK(r.lower_bound == free.makespan);
  // The dive's schedule ends the iterations at its makespan: no more nodes than without it.
  CHECK(r.stats.dive_expanded > 0);
  CHECK(r.stats.expanded <= free.stats.expanded);
}

TEST_CASE("the first dive's probes stop at a loop the clock hides: the workstation under a budget") {
  // Buffer and retrieve the same part for ever: each state is new only by its time. A probe that
  // took it for progress ran 12,500 steps and spent the dive's whole quarter of the budget.
  CompiledRules rs = test::compile_files({"examples/workstation/workstation.fas", "examples/workstation/orders/CSHR.fas"});
  SearchOptions o;
  o.max_nodes = 1000000;
  SearchResult r = plan_schedule(rs, o);
  CHECK(r.proven());
  CHECK(r.makespan == test::units(9));
  CHECK(r.stats.dive_expanded < 50000);  // 2,000 probes of about nine steps, not 250,000 nodes
}

TEST_CASE("a hash collision never prunes a real path: forced collisions are caught, makespans kept") {
  // The state hash cut to 3 bits: nearly every Cycle and Trans probe meets another state with
  // its key; only the second hash tells them apart.
  int collided = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng));
    REQUIRE(rs);
    std::optional<Time> want = uniform_cost(*rs);
    SearchOptions o = test::enhancements(15);
    o.key_bits = 3;
    SearchResult r = plan_schedule(*rs, o);
    CAPTURE(seed);
    REQUIRE(r.found == want.has_value());
    if (!want) continue;
    CHECK(r.proven());
    CHECK(r.makespan == *want);
    collided += r.stats.hash_collisions > 0;
  }
  CHECK(collided > 20);
}

TEST_CASE("an interrupt stops the search at its next node, with what it has") {
  CompiledRules cell = test::compile_files({"examples/two-robot-cell/instances/pump-flashlight.fas"});
  std::atomic<bool> stop{true};
  SearchOptions o;
  o.interrupt = &stop;
  SearchResult r = plan_schedule(cell, o);
  CHECK(r.stopped_by == "interrupted");
  CHECK_FALSE(r.proven());
  CHECK(r.stats.expanded <= 1);
}

TEST_CASE("a plan of 100,000 firings: the search needs no machine stack of that depth") {
  auto rs = test::compile_text(R"(states { (N ?x:int) } init { (N 0) }
    rule step { pre (N ?x) ?x < 100000 delete (N ?x) add (N ?x + 1) }
    goal (N 100000))");
  REQUIRE(rs);
  SearchResult r = plan_schedule(*rs, SearchOptions{});
  REQUIRE(r.found);
  CHECK(r.proven());
  CHECK(r.schedule.size() == 100000);
  CHECK(r.makespan == Time());
}

TEST_CASE("an unconditional tick fires on the facts that arrive at its instant, as a chain run does") {
  auto rs = test::compile_text(R"(states { (A) (B) (C) } init { (A) }
    rule start { pre (A) delete (A) add (B) delay 5 }
    rule tick { pre (B) delete (B) add (C) unconditional every 5 }
    goal (C))");
  REQUIRE(rs);
  SearchResult r = plan_schedule(*rs, SearchOptions{});
  REQUIRE(r.found);
  CHECK(r.makespan == test::units(5));  // B arrives at 5 and the tick at 5 sees it
}

TEST_CASE("interchangeable constants: robots the rules never name, with mirrored static facts") {
  auto pairs = [](const std::string& text) {
    auto rs = test::compile_text(text);
    REQUIRE(rs);
    return search::Symmetry(*rs).pairs().size();
  };
  std::string rules = R"(
    states { (Ready ?r) (Speed ?r ?s:int) (Job ?j) (Done ?j) }
    rule go { pre (Ready ?r) (Speed ?r ?s) (Job ?j) delete (Job ?j) add (Done ?j) delay ?s }
    goal not (Job ?_)
  )";
  CHECK(pairs(rules + "init { (Ready a) (Ready b) (Speed a 2) (Speed b 2) (Job j1) }") == 1);
  // Different speeds: not interchangeable.
  CHECK(pairs(rules + "init { (Ready a) (Ready b) (Speed a 2) (Speed b 3) (Job j1) }") == 0);
  // A rule that names one of them: not interchangeable.
  CHECK(pairs(rules + "init { (Ready a) (Ready b) (Speed a 2) (Speed b 2) (Job j1) }\n"
                      "rule fix { pre (Ready a) (Job ?j) delete (Job ?j) delay 1 }") == 0);
}

TEST_CASE("a state and its mirror image under interchangeable robots have one canonical key") {
  std::string rules = R"(
    states { (Ready ?r) (Speed ?r ?s:int) (Job ?j) (Done ?r ?j) }
    rule go { pre (Ready ?r) (Speed ?r ?s) (Job ?j) delete (Ready ?r) (Job ?j) add (Ready ?r) (Done ?r ?j) delay ?s }
    goal not (Job ?_)
  )";
  // The state after each (robot, job) of `takes` in turn.
  using Takes = std::vector<std::pair<std::string, std::string>>;
  auto key_after = [](const CompiledRules& rs, const Takes& takes) {
    Environment env(rs, MatchKind::Incremental);
    for (const auto& [robot, job] : takes) {
      std::vector<Activation> acts;
      env.activations(acts);
      bool fired = false;
      for (const Activation& a : acts) {
        auto ready = env.facts().fields(a.facts[0]), the_job = env.facts().fields(a.facts[2]);
        if (rs.symbols.text(ready[1].as_symbol()) == robot && rs.symbols.text(the_job[1].as_symbol()) == job) {
          EvaluatedFiring e;
          env.fire(a, e);
          fired = true;
          break;
        }
      }
      REQUIRE(fired);
    }
    search::Symmetry sym(rs);
    search::Symmetry::Key k = sym.canonical(env);
    return std::tuple(k.hash, k.check, env.hash());
  };
  auto same = test::compile_text(rules + "init { (Ready a) (Ready b) (Ready c) (Speed a 2) (Speed b 2) (Speed c 2) (Job j1) (Job j2) }");
  REQUIRE(same);
  // The robots, and the jobs too (no rule names them either).
  std::vector<std::vector<std::string>> classes;
  search::Symmetry found(*same);
  for (const auto& c : found.classes()) {
    classes.emplace_back();
    for (SymbolId m : c) classes.back().push_back(std::string(same->symbols.text(m)));
  }
  CHECK(classes == std::vector<std::vector<std::string>>{{"a", "b", "c"}, {"j1", "j2"}});
  auto [ha, ca, pa] = key_after(*same, {{"a", "j1"}});
  auto [hb, cb, pb] = key_after(*same, {{"b", "j2"}});
  CHECK(pa != pb);  // two states
  CHECK(ha == hb);  // one image
  CHECK(ca == cb);
  // Two robots busy: a-j1 then c-j2 and c-j1 then b-j2 are mirror images (a->c, c->b, b->a).
  auto [h1, c1, p1] = key_after(*same, {{"a", "j1"}, {"c", "j2"}});
  auto [h2, c2, p2] = key_after(*same, {{"c", "j1"}, {"b", "j2"}});
  CHECK(p1 != p2);
  CHECK(h1 == h2);
  CHECK(c1 == c2);
  CHECK(h1 != ha);
  // Robots of different speeds: the jobs are a class, the robots are not.
  auto apart = test::compile_text(rules + "init { (Ready a) (Ready b) (Speed a 2) (Speed b 3) (Job j1) (Job j2) }");
  REQUIRE(apart);
  REQUIRE(search::Symmetry(*apart).classes().size() == 1);
  auto [hx, cx, px] = key_after(*apart, {{"b", "j1"}});
  auto [hy, cy, py] = key_after(*apart, {{"b", "j2"}});
  auto [hz, cz, pz] = key_after(*apart, {{"a", "j1"}});
  CHECK(px != py);
  CHECK(hx == hy);
  CHECK(cx == cy);
  CHECK(hx != hz);
}

TEST_CASE("the symmetry reduction keeps every makespan: random cells of identical robots, and the cell with 3 robots") {
  const test::Seeds seeds = test::Seeds::from_environment();
  int pruned_cells = 0;
  for (unsigned seed : seeds.of(60)) {
    std::mt19937 rng(seed);
    auto rs = test::compile_text(random_cell(rng, seed % 3 == 0 ? 1 : 0, true));
    REQUIRE(rs);
    INFO("seed " << seed);
    std::optional<Time> want = uniform_cost(*rs);
    for (bool wait : {false, true})
      for (int combo : {0b0111, 0b1111}) {  // Commute off (branching symmetry too) and on
        INFO("wait " << wait << ", enhancements " << combo);
        SearchOptions plain = test::enhancements(combo), sym = plain;
        plain.wait = sym.wait = wait;
        sym.symmetry = true;
        SearchResult a = plan_schedule(*rs, plain), b = plan_schedule(*rs, sym);
        REQUIRE(a.found == b.found);
        CHECK(a.makespan == b.makespan);
        if (wait && want) CHECK(b.makespan == *want);
        if (combo & 8) CHECK(b.stats.symmetry_prunes == 0);
        else pruned_cells += b.stats.symmetry_prunes > 0;
      }
  }
  if (!seeds.campaign()) CHECK(pruned_cells > 20);
  // The two-robot cell's flashlight with a third robot, R3, as Adept and CRS are: the same
  // makespan. (Fewer nodes is not promised: a skipped child's states are not in the
  // transposition table for later siblings, and the count can rise.)
  auto read = [](const std::string& rel) {
    std::ifstream in(std::filesystem::path(FASC_SOURCE_DIR) / rel);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  std::string cell = read("examples/two-robot-cell/cell.fas");
  auto at = cell.find("  (Ready CRS)");
  REQUIRE(at != std::string::npos);
  cell.insert(at, "  (Ready R3) (Sites R3 4) (SiteCount R3 4)\n");
  std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("fasc-symmetry-{}", ::getpid());
  std::filesystem::create_directories(dir);
  std::string instance = read("examples/two-robot-cell/instances/flashlight.fas");
  instance.replace(instance.find("import \"../cell.fas\";"), 21, "import \"cell3.fas\";");
  instance.replace(instance.find("import \"../products/"), 20,
                   "import \"" + (std::filesystem::path(FASC_SOURCE_DIR) / "examples/two-robot-cell/products/").string());
  std::ofstream(dir / "cell3.fas") << cell;
  std::ofstream(dir / "main.fas") << instance;
  CompiledRules three = test::compile_files({(dir / "main.fas").string()});
  std::filesystem::remove_all(dir);
  // Adept and R3 only: CRS is also the name of one of the flashlight's subassemblies, which the
  // estimate reads, so it is never taken for interchangeable.
  search::Symmetry found(three);
  REQUIRE(found.pairs().size() == 1);
  CHECK(three.symbols.text(found.pairs()[0].first) == "Adept");
  CHECK(three.symbols.text(found.pairs()[0].second) == "R3");
  SearchOptions plain = test::enhancements(0b0111), sym = plain;
  sym.symmetry = true;
  SearchResult a = plan_schedule(three, plain), b = plan_schedule(three, sym);
  REQUIRE(a.proven());
  REQUIRE(b.proven());
  CHECK(a.makespan == b.makespan);
  CHECK(b.stats.symmetry_prunes > 0);
}
