// The dynamic scheduler of seed 000 in a simulated cell (docs/simulation.md): parts arrive on
// line, each firing's duration is sampled from its rule's distribution, and at every decision
// point a policy chooses what to do from what it knows. The cell's contract is the stdlib's
// conveyor, robot, buffer and operations modules.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "detail/compiled_rules.h"
#include "fas/error.h"
#include "fas/time.h"

namespace fas {

// --- scenarios ---

struct Arrival {
  Time at;
  std::string unit, part;
  std::string product;  // the graph the part is of
};

struct Scenario {
  std::vector<Arrival> arrivals;  // by time, then as listed
  bool random = false;            // made from a `stream` line
  Time mean_interarrival;         // the stream's (what the scheduler may assume); else zero
};

// A scenario that cannot be run: where and why (1-based line and column; 0: no place).
class ScenarioError : public Error {
 public:
  ScenarioError(int at_line, int at_col, const std::string& message)
      : Error(ErrorKind::Scenario, message), line(at_line), col(at_col) {}
  int line, col;
};

// Reads a scenario file's text (docs/simulation.md) against the rule set's graphs; `seed` draws a
// random stream that names no seed of its own. Throws ScenarioError.
Scenario parse_scenario(const std::string& text, const CompiledRules& rs, std::uint64_t seed);

// --- the simulation ---

enum class Policy : std::uint8_t { Search, Priority, Offline };

struct SimulateOptions {
  Policy policy = Policy::Search;
  std::size_t lookahead = 0;            // parts in line the scheduler sees before they arrive
  std::uint64_t decision_nodes = 1500;  // per searched decision
  double decision_ms = 0;               // per searched decision (0: none); makes runs timing-dependent
  std::size_t tt_mb = 1;
  bool sort = false, commute = true;
  std::uint64_t seed = 1;               // the durations' draws
  Time until = Time::infinity();        // stop there, goal or not
  std::uint64_t max_firings = 10'000'000;
  const std::atomic<bool>* interrupt = nullptr;
  // Called every 1000 firings (when set): for a progress line.
  std::function<void(Time now, std::size_t finished, std::size_t decisions)> on_progress;
};

// One firing as it happened.
struct SimFiring {
  Time start, duration, planned;
  RuleId rule;
  std::string action;               // its first action, as text ("" for none)
  std::vector<std::vector<Value>> actions;  // all of them (symbols in SimReport::symbols)
  std::vector<std::string> robots;  // whose Ready it took
  bool productive = false;
};

struct RobotUse {
  std::string robot;
  Time busy, productive, idle, blocked;  // productive: the part of busy in productive operations
};

struct UnitResult {
  std::string unit, product;
  Time first_arrival, finished;  // finished: infinity when not
};

struct SimReport {
  std::string policy;
  SymbolTable symbols;       // the run's: the rule set's and the scenario's units
  bool completed = false;    // every part arrived and the goal holds
  std::string stopped;       // "", "until", "dead-end", "max-firings", "interrupted"
  Time end;                  // the last instant simulated (the makespan when completed)
  std::vector<UnitResult> units;
  std::vector<Arrival> arrivals;
  std::vector<SimFiring> firings;
  std::vector<RobotUse> robots;
  std::vector<std::pair<Time, std::int64_t>> buffer;  // the parts in the buffer, from each time on
  std::int64_t buffer_max = 0;
  double buffer_mean = 0;     // time-weighted, over [0, end]
  // Decisions: every choice among enabled activations; searched: those a search made (more
  // than one choice); proven: searched ones whose search ended with a proof.
  std::size_t decisions = 0, searched = 0, proven = 0, waits = 0;
  std::uint64_t nodes = 0;
  std::vector<double> latency_ms;  // per searched decision, wall time
  [[nodiscard]] std::size_t finished() const;
  [[nodiscard]] Time mean_flow() const;
  [[nodiscard]] Time max_flow() const;
};

// Runs the scenario on the rule set. Throws RunError (a rule's right-hand side) or
// ScenarioError (a scenario the rule set cannot take: no conveyor states, say).
SimReport simulate(const CompiledRules& rs, const Scenario& scenario, const SimulateOptions& options);

// The pictures (docs/simulation.md): a Gantt chart (a lane per robot and for the buffer, the
// operations as labelled bars, arrivals as ticks) and a report (each robot's busy, blocked and
// idle shares, as seed 000's figure 5, and the buffer's occupancy over time). SVG text.
std::string gantt_svg(const SimReport& r);
std::string report_svg(const SimReport& r);

}  // namespace fas
