// A session runs one compiled rule set: its environment (seed 000, Definition 2) is the state
// list, the system time and the delayed state list. Facts go in and out through it; in chain
// mode it fires the best activation, one at a time, and advances time when nothing is enabled.
// Many sessions may share one CompiledRules.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "detail/agenda.h"
#include "detail/run_error.h"
#include "detail/compiled_rules.h"
#include "fas/time.h"
#include "detail/working_memory.h"

namespace fas {

struct ChainFiring {
  Time time;
  RuleId rule;
  std::vector<FactId> facts;                 // the match, per level (invalid at a `not`)
  std::vector<std::vector<Value>> matched;   // the matched facts' fields, per level (none: not reported)
  std::vector<std::vector<Value>> actions;   // the actions it emits, evaluated
  Time delay;                                // when its adds arrive: time + delay
};

class ChainSession {
 public:
  explicit ChainSession(std::shared_ptr<const CompiledRules> rules);
  // The same with `init` as the initial facts in place of rules->init (taken out of the rule set
  // by a caller that made it for this run, and let go once in the working memory).
  ChainSession(std::shared_ptr<const CompiledRules> rules, FactList init);
  ~ChainSession();
  ChainSession(const ChainSession&) = delete;
  ChainSession& operator=(const ChainSession&) = delete;

  [[nodiscard]] const CompiledRules& rules() const;
  [[nodiscard]] const WorkingMemory& facts() const;
  [[nodiscard]] const Agenda& agenda() const;
  [[nodiscard]] Time time() const;
  [[nodiscard]] bool goal_holds() const;
  [[nodiscard]] std::size_t pending() const;  // facts on the delayed list
  // The delayed list: each fact with when it arrives, by due time.
  [[nodiscard]] std::vector<std::pair<Time, std::vector<Value>>> pending_facts() const;
  // When the next delayed facts arrive or an unconditional rule fires (infinity: never).
  [[nodiscard]] Time next_event() const;
  // The environment's state apart from the clock (Environment::relative_hash): a run whose key
  // comes back has looped.
  [[nodiscard]] std::uint64_t state_key() const;

  // Whether a firing reports its matched facts' fields (ChainFiring::matched; on at the start): a
  // caller that shows no matches turns it off, and a firing copies no fields (its facts are
  // gone once it has fired, so they are copied before, or never).
  void set_report_matched(bool on);

  // Adds the rule set's initial facts (done by the constructor) or a host's facts.
  WorkingMemory::Insert assert_fact(std::span<const Value> fields);
  // False when the fact is not there.
  bool retract_fact(FactId id);

  // Fires the best activation; when none is enabled, first advances time to the next delayed
  // facts and unconditional firings. Nothing when nothing is enabled and nothing can come.
  std::optional<ChainFiring> step();
  // The same into `out`, whose buffers are reused (a run of millions of firings allocates
  // nothing for them once they have grown); false for nothing.
  bool step(ChainFiring& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fas
