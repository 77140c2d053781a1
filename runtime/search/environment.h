// A search node's environment (seed 000, Definition 2), kept as one mutable state with an undo
// trail: firing a child or advancing time records what it changed, and backtracking undoes
// exactly that. The matcher follows every fact in and out, so the agenda of each node comes
// from the deltas (incremental), or is rematched from scratch (naive, the reference).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <variant>
#include <vector>

#include <boost/container/small_vector.hpp>
#include <boost/pool/pool_alloc.hpp>

#include "engine/firing.h"
#include "fas/agenda.h"
#include "fas/rule_set.h"
#include "fas/working_memory.h"
#include "match/naive_matcher.h"
#include "match/rete_matcher.h"
#include "search/estimator.h"

namespace fas::search {

enum class MatchKind { Incremental, Naive };

class Environment {
 public:
  Environment(const RuleSet& rs, MatchKind kind);

  [[nodiscard]] Time time() const { return now_; }
  [[nodiscard]] bool goal_holds() const;
  [[nodiscard]] const WorkingMemory& facts() const { return wm_; }
  [[nodiscard]] bool pending() const { return !delayed_.empty(); }
  // The delayed list: by due time, then creation order. Its tree nodes come from a pool and
  // its facts' fields are kept inline (up to 8), so entries coming and going allocate nothing.
  using Key = std::pair<Time, std::uint64_t>;
  using Fields = boost::container::small_vector<Value, 8>;
  using Delayed = std::map<Key, Fields, std::less<Key>, boost::fast_pool_allocator<std::pair<const Key, Fields>>>;
  // The facts on the delayed list, in no particular order.
  struct PendingFacts {
    const Delayed& m;
    struct It {
      Delayed::const_iterator i;
      std::span<const Value> operator*() const { return {i->second.data(), i->second.size()}; }
      It& operator++() { ++i; return *this; }
      bool operator!=(const It& o) const { return i != o.i; }
    };
    [[nodiscard]] It begin() const { return {m.begin()}; }
    [[nodiscard]] It end() const { return {m.end()}; }
  };
  [[nodiscard]] PendingFacts pending_facts() const { return {delayed_}; }
  // The enabled (ordinary) activations, in agenda order.
  void activations(std::vector<Activation>& out) const;
  // A 64-bit hash of the environment: facts, delayed list and time (kept incrementally).
  [[nodiscard]] std::uint64_t hash() const;
  // A second 64-bit hash of the same, independent of hash(): equal hashes with different
  // checks are a collision, which the search counts and never takes for the same state.
  [[nodiscard]] std::uint64_t check() const;

  using Mark = std::size_t;
  [[nodiscard]] Mark mark() const { return trail_.size(); }
  // Fires `a` (which must be enabled): deletes now, adds at time + delay. `out` gets what it did.
  void fire(const Activation& a, EvaluatedFiring& out);
  // Definition 4's time update: to the earliest delayed facts (and unconditional firings due
  // then). False, changing nothing, when nothing is pending.
  bool advance();
  void undo(Mark m);
  // From now on, `e` counts every fact entering and leaving the state and delayed lists (it is
  // given those there now), so that its estimate follows the environment.
  void track(Estimator& e);

 private:
  // A trail entry that must restore a fact's fields keeps them in saved_ (a stack, popped as
  // the trail is): offset and arity.
  struct Inserted { FactId id; };
  struct Erased { std::uint32_t offset; std::uint16_t arity; std::uint64_t tag; };
  struct DelayedIn { Key key; };
  struct DelayedOut { Key key; std::uint32_t offset; std::uint16_t arity; };
  struct TimeWas { Time time; };
  struct TickWas { std::size_t rule; Time time; };
  using Entry = std::variant<Inserted, Erased, DelayedIn, DelayedOut, TimeWas, TickWas>;

  void periodic_activations(std::vector<Activation>& out) const;
  void insert(std::span<const Value> fields, std::uint64_t tag, bool record);
  void delayed_in(Key key, std::span<const Value> fields);
  void delayed_out(Delayed::iterator it, bool keep);  // keep: its fields go on saved_
  std::uint32_t save(std::span<const Value> fields);
  void erase(FactId f, bool record);
  static std::uint64_t fields_hash(std::span<const Value> fields);

  const RuleSet& rs_;
  MatchKind kind_;
  WorkingMemory wm_;
  Agenda agenda_;
  std::unique_ptr<ReteMatcher> rete_;
  std::unique_ptr<NaiveMatcher> naive_;
  Time now_;
  Delayed delayed_;
  std::vector<Time> ticks_;  // per rule: the next tick of an unconditional rule
  std::uint64_t seq_ = 0;
  std::uint64_t facts_hash_ = 0, delayed_hash_ = 0;  // sums, so equal multisets hash alike
  std::uint64_t facts_check_ = 0, delayed_check_ = 0;  // the same sums of the second hash
  std::vector<Entry> trail_;
  std::vector<Value> saved_;
  std::vector<Activation> periodic_;  // scratch for advance(), reused
  Estimator* tracker_ = nullptr;
};

}  // namespace fas::search
