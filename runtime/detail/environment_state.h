// An environment (seed 000, Definition 2) as plain data: the state list, the system time, the
// delayed list and the unconditional rules' next ticks. What a search starts from when it is
// not the rule set's initial environment (a decision in the middle of a simulated or real run).
#pragma once

#include <algorithm>
#include <vector>

#include "fas/time.h"
#include "detail/value.h"

namespace fas {

struct EnvironmentState {
  Time time;
  // The state list, oldest first: the order gives the facts their recency (the agenda's order).
  std::vector<std::vector<Value>> facts;
  struct Pending {
    Time at;
    std::vector<Value> fields;
  };
  // The delayed list: facts and when they enter the state list (in this order when due together).
  std::vector<Pending> delayed;
  // Per rule, the next tick of an unconditional rule; empty: each at its first period.
  std::vector<Time> ticks;
};

// The delayed list by time, the order of facts due together kept (the order they come in): what
// a decision's known state needs after joining what it knows from several places.
inline void order_delayed(EnvironmentState& st) {
  std::stable_sort(st.delayed.begin(), st.delayed.end(), [](const auto& a, const auto& b) { return a.at < b.at; });
}

}  // namespace fas
