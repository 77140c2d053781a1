// A session runs one compiled rule set: its environment (seed 000, Definition 2) is the state
// list, the system time and the delayed state list. Facts go in and out through it; in chain
// mode it fires the best activation, one at a time, and advances time when nothing is enabled.
// Many sessions may share one RuleSet.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "fas/agenda.h"
#include "fas/rule_set.h"
#include "fas/time.h"
#include "fas/working_memory.h"

namespace fas {

// A rule's right-hand side could not be computed (e.g. integer overflow, a negative delay).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Firing {
  Time time;
  RuleId rule;
  std::vector<FactId> facts;                 // the match, per level (invalid at a `not`)
  std::vector<std::vector<Value>> matched;   // the matched facts' fields, per level
  std::vector<std::vector<Value>> actions;   // the actions it emits, evaluated
  Time delay;                                // when its adds arrive: time + delay
};

class Session {
 public:
  explicit Session(std::shared_ptr<const RuleSet> rules);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  [[nodiscard]] const RuleSet& rules() const;
  [[nodiscard]] const WorkingMemory& facts() const;
  [[nodiscard]] const Agenda& agenda() const;
  [[nodiscard]] Time time() const;
  [[nodiscard]] bool goal_holds() const;
  [[nodiscard]] std::size_t pending() const;  // facts on the delayed list

  // Adds the rule set's initial facts (done by the constructor) or a host's facts.
  WorkingMemory::Insert assert_fact(std::span<const Value> fields);
  // False when the fact is not there.
  bool retract_fact(FactId id);

  // Fires the best activation; when none is enabled, first advances time to the next delayed
  // facts and unconditional firings. Nothing when nothing is enabled and nothing can come.
  std::optional<Firing> step();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fas
