// The scheduler of seed 000, section 4: IDA* over environments, minimising the time at which the
// goal holds (the makespan). Each enhancement can be switched off to measure it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "detail/environment_state.h"
#include "detail/compiled_rules.h"
#include "detail/match_kind.h"
#include "fas/proof.h"
#include "fas/time.h"

namespace fas {

// Where a running search is, for a progress display.
struct SearchProgress {
  std::uint64_t iteration = 0;
  Time bound;
  std::uint64_t expanded = 0;
  double seconds = 0;
};

// The largest transposition table a search takes (--tt-mb), in MiB.
inline constexpr std::size_t kMaxTranspositionMb = std::size_t{1} << 20;

struct SearchOptions {
  // Where the search starts: the rule set's initial environment, or this one (a decision in the
  // middle of a run). The schedule's times and the makespan are the system's, not from the start.
  const EnvironmentState* start = nullptr;
  bool sort = true;     // Sort: children by f (here: by priority when h ties)
  bool cycle = true;    // Cycle: prune a state already on the path
  bool trans = true;    // Trans: a transposition table of searched states
  bool commute = true;  // firings at one instant that commute: one order only
  // Interchangeable constants (search/symmetry.h): Cycle and Trans know a state by its canonical
  // image under their permutations; with `commute` off, a child mirroring an earlier sibling
  // under a swap that leaves the node's environment unchanged is skipped too.
  bool symmetry = false;
  std::size_t tt_mb = 64;  // 0: none; at most kMaxTranspositionMb
  bool wait = false;    // also wait for the next event when something is enabled
  // How each node's activations are found (detail/match_kind.h): with a native module, its joins
  // afresh from its memories; without one, the RETE interpreter's deltas. Naive: every rule
  // rematched at every node (seed 000's Algorithms 1-2).
  MatchKind match = MatchKind::Recompute;
  // Threads searching (search/parallel.h): 1 is the serial search. The makespan does not depend
  // on it; the schedule of a large search may be another of the same makespan.
  unsigned threads = 1;
  // With threads: iterations run on one thread until one expands this many nodes (tests: 0, to
  // split every iteration).
  std::uint64_t parallel_from = 50'000;
  // Budgets, each for the whole search (the first dive included); 0: no limit. A budget that
  // ends the search leaves the best schedule found so far, not proven.
  std::uint64_t max_nodes = 0;
  double time_limit = 0;         // seconds
  std::size_t max_memory_mb = 0; // the process's resident memory
  // For tests: the state hash cut to its low `key_bits` bits, so that collisions are frequent and
  // their check (a second, independent hash) is exercised. 64 in use.
  int key_bits = 64;
  // Set (by a signal handler, another thread) to stop the search at its next node.
  const std::atomic<bool>* interrupt = nullptr;
  // Called about once a second while the search runs (when set), and once when it ends.
  std::function<void(const SearchProgress&)> on_progress;
  std::function<void()> on_progress_end;
};

struct PlanStep {
  Time time;
  RuleId rule;
  std::vector<std::vector<Value>> actions;
  Time duration;
};

struct SearchStats {
  std::uint64_t iterations = 0, expanded = 0, generated = 0, tt_hits = 0, cycle_prunes = 0,
                commute_prunes = 0;
  std::uint64_t dive_expanded = 0;  // the first dive's nodes (not in `expanded`)
  // States whose hashes matched while their second hashes did not (Cycle and Trans).
  std::uint64_t hash_collisions = 0;
  std::uint64_t symmetry_prunes = 0;  // children skipped as a sibling's mirror image
  double seconds = 0;
  // A parallel search's: the threads, the nodes each expanded in the split iterations, and the
  // share of their time they waited (for the split, or for the last subtree of an iteration).
  unsigned threads = 1;
  std::vector<std::uint64_t> thread_expanded;
  double idle_share = 0;
};


// The deepest state a search entered within its bound, by firings and time updates from the
// start: where a search that finds no schedule got to (what `fasc run` explains on exit 5).
struct DeepestState {
  std::size_t depth = 0;  // steps from the start (firings and time updates)
  Time time;
  std::vector<std::vector<Value>> facts;  // its state list, in time-tag order
};

struct SearchResult {
  bool found = false;
  DeepestState deepest;
  Proof proof = Proof::BestFound;
  // "", "max-nodes", "time-limit", "max-memory" or "interrupted"
  std::string stopped_by;
  Time makespan;
  // No schedule (of the space searched) ends before it: the last IDA* bound reached.
  Time lower_bound;
  std::vector<PlanStep> schedule;
  SearchStats stats;
  [[nodiscard]] bool proven() const { return found && proof != Proof::BestFound; }
};

// Throws RunError when a rule's right-hand side cannot be computed.
SearchResult plan_schedule(const CompiledRules& rs, const SearchOptions& options);

}  // namespace fas
