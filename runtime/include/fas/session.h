// A session: one running cell on a shared RuleSet, as seed 000's scheduler inside a control
// kernel. Events come in (facts asserted and retracted, the clock advanced, operations reported
// finished); decisions go out (the agenda's next firing, the search's best next firing within a
// budget, a whole schedule); every firing reaches the host through a callback with its actions'
// bound values. Its environment is the state list, the system time and the delayed list
// (Definition 2), plus the operations under way. docs/embedding.md walks through it.
//
// Threads: a Session is used by one thread at a time; sessions share nothing but their RuleSet,
// so one per thread runs without locks. Errors: every call that cannot do what it is asked
// throws fas::Error and changes nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fas/fact.h"
#include "fas/proof.h"
#include "fas/rule_set.h"
#include "fas/time.h"

namespace fas {

// An operation under way: a firing with a delay whose adds are still to come. 0: none.
using OperationId = std::uint64_t;

struct Firing {
  std::string rule;
  Time time;                  // when it fired
  Time duration;              // its planned delay: its adds are due at time + duration
  std::vector<Fact> actions;  // what the host is to do, the rule's variables bound
  OperationId operation = 0;  // nonzero: an operation whose adds wait for it to end
};

// When an operation's adds come in.
enum class Completion : std::uint8_t {
  Timed,     // at its planned end, as the clock passes it (or earlier, when reported finished)
  Reported,  // only when the host reports it finished (a real cell: the robot says so)
};

struct SessionOptions {
  Completion completion = Completion::Timed;
};

// What a decision may spend; 0: no limit (of that kind). The defaults are the simulator's.
struct Budget {
  std::uint64_t nodes = 1500;
  double milliseconds = 0;  // wall time: makes decisions depend on the machine's speed
  std::size_t tt_mb = 1;    // the transposition table
};


struct ScheduleStep {
  Time time;
  std::string rule;
  std::vector<Fact> actions;
  Time duration;
};

struct Schedule {
  bool found = false;       // a schedule reaching the goal (within the budget)
  Proof proof = Proof::BestFound;
  std::string stopped_by;   // "", "max-nodes", "time-limit", "max-memory"
  Time makespan;            // the time the goal holds (the system's clock, not from now)
  Time lower_bound;         // no schedule ends before it
  std::vector<ScheduleStep> steps;
  std::uint64_t nodes = 0;  // expanded
  [[nodiscard]] bool proven() const { return found && proof != Proof::BestFound; }
};

struct Decision {
  // What was fired now (nothing: wait for the next event, or nothing is enabled).
  std::optional<Firing> fired;
  bool searched = false;  // false: one choice or none, no search needed
  Schedule schedule;      // the schedule behind the choice, when searched
  Time next_event;        // when the next fact or operation is due (infinity: none known)
};

struct PlanOptions {
  std::uint64_t max_nodes = 0;
  double time_limit = 0;    // seconds
  std::size_t tt_mb = 64;
  bool wait = false;        // also consider waiting while something is enabled (proves Optimal)
  // Threads searching (docs/language.md, `--threads`): the makespan is the same; a search that
  // ends in iterations under 50,000 nodes is the serial one.
  unsigned threads = 1;
};

struct Operation {
  OperationId id;
  std::string rule;
  Time started, planned_end;
  std::vector<Fact> adds;  // what comes in when it ends
};

struct SessionStats {
  std::uint64_t firings = 0, decisions = 0, searched = 0, proven = 0, nodes = 0;
};

class Session {
 public:
  // The rule set's initial environment at time 0.
  explicit Session(RuleSet rules, SessionOptions options = {});
  ~Session();
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Called with every firing (decide, step, and an unconditional rule's as time passes).
  void on_firing(std::function<void(const Firing&)> callback);

  // --- events in ---
  // Adds a fact now. False when it is there already. Throws Input when no declared state
  // has its shape.
  bool assert_fact(const Fact& fact);
  // A fact known to come at `at` (a part seen on the conveyor): it enters the state list then,
  // and decisions know it is coming. Throws Input when `at` is before now.
  void assert_fact_at(const Fact& fact, Time at);
  // Throws Input when the fact is not there.
  void retract_fact(const Fact& fact);
  // The clock moves to `to`: the facts due by then come in (operations too, in Timed mode),
  // time by time, and unconditional rules fire at their ticks. Throws Input when `to` is before now.
  void advance(Time to);
  // The operation ended now, early or late: its adds come in now. Throws Input when there is
  // no such operation under way.
  void finished(OperationId op);

  // --- decisions out ---
  // Fires the agenda's best activation (priority, then recency); when none is enabled, first
  // moves the clock to the next event. Nothing when nothing is enabled and nothing is due
  // (or only reported operations are).
  std::optional<Firing> step();
  // The search's choice from what the session knows now (its facts, the facts announced with
  // assert_fact_at, operations ending at their planned ends): fires the first step of the best
  // schedule found within the budget if it starts now, else fires nothing (waiting is better).
  // With one activation enabled it fires it without a search. Throws Run.
  Decision decide(const Budget& budget = {});
  // A whole schedule from now, fired nothing. Throws Run.
  [[nodiscard]] Schedule plan(const PlanOptions& options = {}) const;

  // --- what is ---
  [[nodiscard]] const RuleSet& rules() const;
  [[nodiscard]] Time time() const;
  [[nodiscard]] bool goal_holds() const;
  [[nodiscard]] std::vector<Fact> facts() const;  // the state list, oldest first
  [[nodiscard]] std::vector<Operation> operations() const;  // under way, in the order started
  [[nodiscard]] Time next_event() const;
  [[nodiscard]] SessionStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fas
