// Firings at the same instant that commute, explored in one order only (a sleep set, Godefroid
// 1996). Two enabled activations commute when each leaves the other enabled and the two orders
// end in the same environment:
//   - neither deletes a fact the other matched (or deletes),
//   - neither adds a fact at once (delay 0) when the other's rule has a `not`, and neither adds
//     at once a fact equal to one the other deletes.
// Delayed adds arrive at the same instants in either order, and a firing's adds, actions and
// delay come from its own match only, so then both orders reach one environment. The search
// keeps, per node, the activations asleep there: siblings already searched that commute with
// every firing since; docs/architecture.md ("Commuting firings") says why the bound stays exact.
#pragma once

#include <cstdint>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "engine/firing.h"
#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "detail/working_memory.h"

namespace fas::search {

// A footprint with its facts by their fields, not their ids: what another environment in the
// same state (a parallel search's thread) takes over (search/parallel.h).
struct PortableFootprint {
  RuleId rule;
  std::vector<std::vector<Value>> matched;  // per level; empty at a `not`
  std::vector<std::vector<Value>> deleted;
  boost::container::small_vector<std::uint64_t, 4> deleted_hashes, added_now;
  bool has_not = false;
};

// What a firing reads and writes, taken before it changes anything.
struct Footprint {
  RuleId rule;
  boost::container::small_vector<FactId, 8> matched;      // the activation's facts
  boost::container::small_vector<FactId, 4> deleted;
  boost::container::small_vector<std::uint64_t, 4> deleted_hashes;  // their fields' hashes
  boost::container::small_vector<std::uint64_t, 4> added_now;       // fields' hashes, delay 0
  bool has_not = false;

  // Before the firing: what it matches and deletes. After it: what it added at once.
  void assign(const CompiledRules& rs, const WorkingMemory& wm, const Activation& a);
  void set_adds(const EvaluatedFiring& e);
  // The same activation: rule and facts (facts asleep stay alive, so their ids are not reused).
  [[nodiscard]] bool same(const Activation& a) const;
  // By fields, from `wm` (where its facts are alive), and back into another working memory with
  // the same facts: false when one is not there (then it is not taken over).
  [[nodiscard]] PortableFootprint portable(const WorkingMemory& wm) const;
  bool assign(const PortableFootprint& p, const WorkingMemory& wm);
};

[[nodiscard]] bool commute(const Footprint& a, const Footprint& b);

}  // namespace fas::search
