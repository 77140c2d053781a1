// The assembly heuristic (seed 000, section 4.3, made admissible for several robots): from the
// AND/OR graphs and the assemblies at robots now (facts matching `held`, on the state list or
// on the delayed list), the least time still needed to finish every graph's product. For each
// graph, bottom-up over the nodes: an assembly at a robot costs nothing more; a part not at a
// robot costs one fetch; any other node the cheapest op making it, its time plus
//   work: the sum of its children's costs (all the work left, done one at a time), or
//   path: the largest of its children's costs (the critical path, any number working at once).
// h = max(the largest path, the total work / robots). When the held pattern also names a unit (a
// copy of a product: `held (Has ?_ ?unit ?assembly)`), each unit that has an assembly at a robot
// counts as one product of its graph, as does each unit a `units` fact puts in play (its graph
// named there), and a unit with neither counts nothing (a stream of products of the same
// graphs); without units, every imported graph's product counts once. Each is a lower bound on the time left:
// every op of the remaining tree and every fetch must be done, by at most `robots` at a time,
// and no op can start before its children exist. (The tree the bound takes may fetch parts that
// are inside assemblies already made; that only lowers the bound.) Times are exact (fas/time.h),
// so the work / robots rounds up: a makespan is a whole number of ticks.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "detail/compiled_rules.h"
#include "detail/working_memory.h"
#include "engine/environment.h"
#include "engine/firing.h"

namespace fas::search {

class Estimator final : public FactCounter {
 public:
  explicit Estimator(const CompiledRules& rs);

  [[nodiscard]] bool zero() const { return rs_.heuristic.kind == Heuristic::Kind::Zero; }

  // Kept incrementally: the search's environment reports each fact entering or leaving the
  // state list or the delayed list (delta +1 or -1), and `current()` is h of what it holds.
  // What a fact counts is remembered by its hashes (Memo).
  void count(std::span<const Value> fields, const FactHash& hash, int delta) override;
  [[nodiscard]] Time current() const { return zero() ? Time() : combine(counts_); }
  // h once a firing is done, without doing it: its deletes leave, its adds (at once or on
  // their way) come. What Sort needs to order children, at the cost of the counts alone.
  Time after(const WorkingMemory& wm, const EvaluatedFiring& firing);

  // From scratch (the reference the incremental count is tested against). `pending` are the
  // delayed list's facts: what is on its way to a robot counts as there.
  template <class Pending>
  Time estimate(const WorkingMemory& wm, const Pending& pending) const {
    if (zero()) return Time();
    reset(scratch_);
    for (std::size_t id = 0; id < wm.id_bound(); ++id)
      if (wm.alive(FactId::from_index(id))) add(scratch_, wm.fields(FactId::from_index(id)), 1);
    for (const auto& fields : pending) add(scratch_, fields, 1);
    return combine(scratch_);
  }

 private:
  // Per product (a graph's, or a unit's of a graph), per node of its graph: the facts saying it
  // is held. A unit's entry counts while it holds anything; a graph's (no units) always.
  struct Product {
    Value unit = Value::integer(0);
    std::uint32_t graph = 0;
    bool always = false;
    int total = 0;       // held facts
    int registered = 0;  // `units` facts
    std::vector<int> counts;
    // Its root's work and path as combine() last computed them, while `fresh` (its counts have
    // not changed since): a firing changes one product's counts, so only that one is computed
    // again.
    mutable bool fresh = false;
    mutable Time work, path;
    // Bit n: counts[n] > 0 (graphs of at most 64 nodes), all that root_cost reads of the counts.
    std::uint64_t held = 0;
  };
  using Counts = std::vector<Product>;
  // What after() changed, to put back: each product's cache as it was before its counts changed,
  // and each count's change (node -1: the product's `units` facts), undone newest first without
  // testing the facts again.
  struct Saved {
    std::size_t product;
    bool fresh;
    Time work, path;
  };
  struct Change {
    std::uint32_t product;
    std::int32_t node;
    int delta;
  };
  struct Journal {
    std::vector<Saved> saved;
    std::vector<Change> changes;
  };
  void reset(Counts& counts) const;
  Product& product(Counts& counts, const Value& unit, std::uint32_t graph) const;
  struct GraphInfo {
    std::vector<std::size_t> order;  // bottom-up
    std::vector<Time> op_time;       // per op: the time the estimate gives it
    // Graphs of at most 64 nodes: root_cost by the set of nodes held (Product::held). A search
    // meets the same few sets of a product's subassemblies again and again (pump-gearbox: a
    // root_cost was 900 instructions, 7% of a node), and the set is the whole key, so a hit is
    // exact. Direct-mapped, as the transposition table is: a set takes its slot from whatever
    // was there, and the search allocates nothing for it.
    struct RootCost {
      std::uint64_t held = 0;
      bool valid = false;
      Time work, path;
    };
    mutable std::vector<RootCost> root_costs;  // kRootCosts, or none (a larger graph)
  };
  static constexpr std::size_t kRootCosts = 1024;
  // `journal`: each product changed is saved there first (once), and each change of a count
  // noted. Most facts are neither `held` nor `units` facts, and most of the calls (every fact in
  // and out, two a child in Sort) are told so by the arity and first constant of each, inline (a
  // fifth of the calls got past them on the two-robot cell).
  void add(Counts& counts, std::span<const Value> fields, int delta, Journal* journal = nullptr) const {
    if (may_count(fields)) add_counted(counts, fields, delta, journal);
  }
  [[nodiscard]] bool may_count(std::span<const Value> fields) const { return heads_[0].may_pass(fields) || heads_[1].may_pass(fields); }
  void add_counted(Counts& counts, std::span<const Value> fields, int delta, Journal* journal) const;
  // One count of product p changed by delta: its `units` facts' (node < 0, not in its cost), or
  // the held count of a node, and the set of nodes held with it (its cost no longer fresh). What
  // add_counted does for each change it makes, after() to undo one, and count() to replay one.
  static void change(Product& p, std::int32_t node, int delta) {
    if (node < 0) {
      p.registered += delta;
      return;
    }
    auto n = static_cast<std::size_t>(node);
    p.fresh = false;
    bool was = p.counts[n] > 0;
    p.counts[n] += delta;
    p.total += delta;
    if (n < 64 && was != (p.counts[n] > 0)) p.held ^= std::uint64_t{1} << n;
  }
  // What an alpha test needs first: its arity, and one of its constants (field -1: none).
  struct Head {
    std::uint16_t arity = 0;
    std::int32_t field = -1;
    Value value = Value::integer(0);
    explicit Head(const AlphaNode* a);
    [[nodiscard]] bool may_pass(std::span<const Value> fields) const {
      return fields.size() == arity && arity > 0 && (field < 0 || fields[static_cast<std::size_t>(field)] == value);
    }
  };
  Time combine(const Counts& present) const;
  // A product's root: its work and its path (infinite: no op sequence makes it).
  std::pair<Time, Time> root_cost(const Product& product) const;

  const CompiledRules& rs_;
  std::vector<GraphInfo> graphs_;
  // Per symbol: the graph nodes it names (graph, node); a name may be in several graphs.
  std::vector<boost::container::small_vector<std::pair<std::uint32_t, std::uint32_t>, 2>> nodes_by_name_;
  std::vector<std::int32_t> graph_by_name_;  // per symbol: the graph it names, or -1
  Time fetch_;
  std::array<Head, 2> heads_;  // the heuristic's `held` and `units` tests (arity 0: none)
  Counts counts_;
  mutable Counts scratch_;
  mutable std::vector<Time> work_, path_;  // scratch for combine(), reused
  Journal journal_;                        // scratch for after() and count(), reused
  // What a fact counts (the counts it changes: product, node, -1 for a `units` fact), by its
  // hashes: a search meets the same few facts again and again, each going in and out at every
  // node (pump-gearbox: a `Has` fact's count, tested and looked up each time, was 5% of a native
  // node). Direct-mapped, as the transposition table is, and allocated once. A fact that changes
  // more counts than an entry holds is counted afresh each time.
  struct Memo {
    std::uint64_t main = 0, alt = 0;
    bool known = false;   // the entry holds a fact (none of whose changes may be)
    std::uint32_t n = 0;  // its changes
    std::array<std::pair<std::uint32_t, std::int32_t>, 4> at;
  };
  static constexpr std::size_t kMemo = 1024;
  std::vector<Memo> memo_;
};

}  // namespace fas::search
