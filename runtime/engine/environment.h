// The environment core (seed 000, Definition 2): the state list, the system time, the delayed
// list and the unconditional rules' ticks, with Definition 4's time update. One implementation
// under chain runs (fas::ChainSession), the search and the simulator. With its undo trail on (the
// search), firing a child or advancing time records what it changed, and backtracking undoes
// exactly that; off (chain runs, the simulator), nothing is recorded. The matcher follows every
// fact in and out, so the agenda comes from the deltas (incremental: the RETE interpreter, or the
// rule set's native module when it has one), or the activations are joined afresh from the native
// module's memories at each ask (recompute: the agenda stays empty, activations() gives them), or
// rematched from scratch (naive, the reference); detail/match_kind.h.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <variant>
#include <vector>

#include "engine/firing.h"
#include "detail/agenda.h"
#include "detail/environment_state.h"
#include "detail/array_pool.h"
#include "detail/compiled_rules.h"
#include "detail/match_kind.h"
#include "detail/working_memory.h"
#include "match/naive_matcher.h"
#include "match/delta_matcher.h"

namespace fas {

enum class Trail { On, Off };

// Told of every fact entering (+1) and leaving (-1) the state and the delayed list taken together
// (the search's estimator, which follows the environment so), with its hashes (fact_hash(fields)),
// by which a counter can know a fact it has met before. A delayed fact that arrives is not a
// change to them (nor is its arrival undone); one that arrives where the same fact already is
// leaves (-1), and comes back when that is undone.
class FactCounter {
 public:
  virtual void count(std::span<const Value> fields, const FactHash& hash, int delta) = 0;

 protected:
  ~FactCounter() = default;
};

// An unconditional rule's firing at a tick, as advance() did it: the match (ids and fields, taken
// before the firing) and what the firing did.
struct PeriodicFiring {
  Activation activation;
  std::vector<std::vector<Value>> matched;
  std::vector<std::vector<Value>> actions;
  Time delay;
};

class Environment {
 public:
  // The rule set's initial environment, or `start` when given. `init`, when given, holds the
  // initial facts in place of rs.init, and is taken: its values become the working memory's
  // fields where they lie (a caller that took them out of the rule set: a data file's million
  // facts held twice otherwise, or copied once).
  Environment(const CompiledRules& rs, MatchKind kind, Trail trail = Trail::On, const EnvironmentState* start = nullptr,
              FactList* init = nullptr);
  // The matcher and the agenda point into this object.
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  [[nodiscard]] Time time() const { return now_; }
  [[nodiscard]] bool goal_holds() const;
  [[nodiscard]] const WorkingMemory& facts() const { return wm_; }
  [[nodiscard]] bool pending() const { return !delayed_.empty(); }
  // The delayed list: by due time, then creation order, as a sorted vector (it holds the
  // operations in flight, a few entries; a search adds and removes one at nearly every node, and a
  // tree's node allocation and rebalancing cost more than moving a few entries). An entry names
  // its fact's fields in the working memory's pool (so an entry that moves moves a few words, and
  // its fact arrives there without a copy), and once grown, entries coming and going allocate
  // nothing.
  using Key = std::pair<Time, std::uint64_t>;
  // A delayed fact's terms in the hash sums (HashSums::delayed_terms): made when it is put on the
  // list, and taken off with it (a search's node puts each fact on and off twice).
  struct DelayedTerms {
    std::uint64_t main = 0, check = 0;
  };
  struct Pending {
    std::uint32_t offset;  // of its fields in the working memory's pool (WorkingMemory::stored)
    std::uint16_t arity;
    FactHash hash;  // fact_hash(fields)
    DelayedTerms terms;
  };
  // Sorted by key; an entry goes in at the place a scan from the end finds (a fact scheduled now
  // is due after most of those in flight; one put back by an undo goes where it was).
  using Delayed = std::vector<std::pair<Key, Pending>>;
  // The facts on the delayed list, in no particular order.
  struct PendingFacts {
    const Delayed& m;
    const WorkingMemory& wm;
    struct It {
      Delayed::const_iterator i;
      const WorkingMemory* wm;
      std::span<const Value> operator*() const { return wm->stored(i->second.offset, i->second.arity); }
      It& operator++() { ++i; return *this; }
      bool operator!=(const It& o) const { return i != o.i; }
    };
    [[nodiscard]] It begin() const { return {m.begin(), &wm}; }
    [[nodiscard]] It end() const { return {m.end(), &wm}; }
  };
  [[nodiscard]] PendingFacts pending_facts() const { return {delayed_, wm_}; }
  // f(due time, fields) for each fact on the delayed list, by due time.
  template <class F>
  void for_each_pending(F&& f) const {
    for (const auto& [key, p] : delayed_) f(key.first, wm_.stored(p.offset, p.arity));
  }
  // The enabled (ordinary) activations, in agenda order.
  void activations(std::vector<Activation>& out) const;
  // The agenda (incremental matching only; empty when recomputing, which activations() reads).
  [[nodiscard]] const Agenda& agenda() const { return agenda_; }
  // Per rule, the next tick of an unconditional rule.
  [[nodiscard]] const std::vector<Time>& ticks() const { return ticks_; }
  // This environment as data: what a search elsewhere can start from.
  [[nodiscard]] EnvironmentState snapshot() const;
  // A 64-bit hash of the environment: facts, delayed list and time (kept incrementally).
  [[nodiscard]] std::uint64_t hash() const;
  // A second 64-bit hash of the same, independent of hash(): equal hashes with different
  // checks are a collision, which the search counts and never takes for the same state.
  [[nodiscard]] std::uint64_t check() const;
  // The state without the clock: the facts, the delayed facts by how long until they are due, and
  // the unconditional rules' next ticks likewise. Equal in two states of one run when the run
  // has come back to where it was, later (a chain run that loops).
  [[nodiscard]] std::uint64_t relative_hash() const;
  // The sums hash() and check() are made of, each fact's and delayed fact's terms added (one
  // definition, for a caller hashing the environment with some facts replaced: the symmetry
  // reduction's canonical state, search/symmetry.h).
  struct HashSums {
    std::uint64_t facts = 0, delayed = 0, facts_check = 0, delayed_check = 0;
    void fact(std::span<const Value> fields, int sign) { fact(fact_hash(fields), sign); }
    void delayed_fact(Time due, std::span<const Value> fields, int sign) { delayed_fact(due, fact_hash(fields), sign); }
    // The same from the fact's hashes.
    void fact(FactHash h, int sign);
    void delayed_fact(Time due, FactHash h, int sign) { add_delayed(delayed_terms(due, h), sign); }
    // A delayed fact's two terms, and their adding (+1) or taking off (-1).
    static DelayedTerms delayed_terms(Time due, FactHash h);
    void add_delayed(const DelayedTerms& t, int sign);
    [[nodiscard]] std::uint64_t hash(Time now) const;
    [[nodiscard]] std::uint64_t check(Time now) const;
  };
  [[nodiscard]] const HashSums& hash_sums() const { return sums_; }

  using Mark = std::size_t;
  [[nodiscard]] Mark mark() const { return trail_.size(); }
  // Fires `a` (which must be enabled): deletes now, adds at time + delay. `out` gets what it did.
  void fire(const Activation& a, EvaluatedFiring& out);
  // The same in two steps, for a caller that changes the delay in between (the simulator's
  // sampled durations): evaluate (from the match, changing nothing), then apply.
  void evaluate(const Activation& a, EvaluatedFiring& out) const;
  void apply(const Activation& a, const EvaluatedFiring& e);
  // Refraction (chain runs, the simulator; trail off): the fired activation does not fire again
  // while its match holds.
  void retire(Agenda::Handle h);
  // Definition 4's time update: to the earliest delayed facts (and unconditional firings due
  // then, reported in `periodic` when given). False, changing nothing, when nothing is pending.
  bool advance(std::vector<PeriodicFiring>* periodic = nullptr);
  // A host's clock: the system time moves on to `t` (now <= t <= next_event()), nothing due.
  void set_time(Time t);
  // The time of the next delayed fact or unconditional firing (infinity: none).
  [[nodiscard]] Time next_event() const;
  void undo(Mark m);
  // A host's facts: in now (inserted false: already there), out now (false: not there), in at `at`.
  WorkingMemory::Insert assert_fact(std::span<const Value> fields);
  bool retract_fact(FactId id);
  void schedule(Time at, std::span<const Value> fields);
  // From now on, `c` counts every fact entering and leaving the state and delayed lists (it is
  // given those there now), so that its estimate follows the environment.
  void track(FactCounter& c);

 private:
  // A fact's fields stay where they are in the working memory's pool while the trail can bring
  // them back: an erased fact is held (WorkingMemory::Keep::Entry: its id, fields and index entry
  // kept; Erased: its tag), and a delayed fact's fields are kept from its firing on (DelayedIn),
  // through its arrival (Arrived: its entry as it was, and the id it took, none when the state
  // had it already), which the undo puts back on the list as it was. Nothing is copied or hashed
  // again. A fact's coming or going keeps the matcher's log mark from before it
  // (DeltaMatcher::log_mark). An insert or arrival that revived a held fact (the same fields
  // added again on the way down, a firing's `delete` then `add` of `(Controller Free)`) holds it
  // again when undone, for the erase's undo further up.
  struct Inserted { FactId id; bool revived; std::size_t log; };
  struct Erased { std::uint64_t tag; FactId id; std::size_t log; };
  struct DelayedIn { Key key; };
  struct Arrived { Key key; Pending pending; FactId id; bool revived; std::size_t log; };
  struct TimeWas { Time time; };
  struct TickWas { std::size_t rule; Time time; };
  using Entry = std::variant<Inserted, Erased, DelayedIn, Arrived, TimeWas, TickWas>;

  void periodic_activations(std::vector<Activation>& out) const;
  void record(Entry e) {
    if (trail_on_) trail_.push_back(std::move(e));
  }
  // `known`: the fact's hashes when the caller has them.
  WorkingMemory::Insert insert(std::span<const Value> fields, std::uint64_t tag, bool record, const FactHash* known = nullptr);
  // The facts a run starts from, in order (each a range of values), unrecorded: room made
  // once, and each fact's index entry fetched a few facts ahead (insert_ahead: n facts, the
  // fields of the i-th, and its insert given its hashes).
  template <class Facts>
  void insert_initial(const Facts& facts);
  template <class Fields, class Insert>
  void insert_ahead(std::size_t n, Fields fields_of, Insert insert_one);
  // The same for a list whose values the working memory takes as its own (Environment's `init`).
  void adopt_initial(FactList& facts);
  // insert()'s part after the working memory's, and its undo (the fact out of the working memory
  // again, keeping what `keep` says: held again when the insert revived it). `tell`: the tracker
  // is told (not when the fact moves between the state and the delayed list).
  void admitted(WorkingMemory::Insert r, std::span<const Value> fields, bool record, bool tell = true);
  void unadmit(FactId id, std::size_t log, WorkingMemory::Keep keep, bool tell);
  // A fact onto the delayed list (its fields stored in the pool), an entry back onto it as it
  // was, and an entry off it (its fields left where they are: the caller's to insert or release).
  void delayed_in(Key key, std::span<const Value> fields);
  void delayed_back(Key key, const Pending& p, bool tell = true);
  Pending delayed_out(Delayed::iterator it, bool tell = true);
  void erase(FactId f, bool record);
  // The undos of a recorded insert, erase and arrival.
  void undo(const Inserted& x);
  void undo(const Erased& x);
  void undo(const Arrived& x);

  const CompiledRules& rs_;
  MatchKind kind_;
  bool trail_on_;
  WorkingMemory wm_;
  Agenda agenda_;
  std::unique_ptr<DeltaMatcher> delta_;  // incremental: the RETE interpreter, or the rule set's native module
  std::unique_ptr<NaiveMatcher> naive_;
  Time now_;
  Delayed delayed_;
  std::vector<Time> ticks_;  // per rule: the next tick of an unconditional rule
  std::vector<FiringShape> shapes_;  // per rule: what evaluating its firing reads of it
  bool periodic_rules_ = false;  // some rule is unconditional
  std::uint64_t seq_ = 0;
  HashSums sums_;  // sums, so equal multisets hash alike
  std::vector<Entry> trail_;
  std::vector<Activation> periodic_;  // scratch for advance(), reused
  std::vector<std::uint64_t> periodic_tags_;  // the same's facts' tags, per activation per level
  FactCounter* tracker_ = nullptr;
};

}  // namespace fas
