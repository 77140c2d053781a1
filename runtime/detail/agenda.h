// The conflict set: every activation (a rule with the facts of one match), updated in place as
// facts come and go. Order: higher priority first; then recency, as CLIPS's depth strategy: the
// time tags of each activation's facts, newest first, compared in turn, the newer wins (so the
// match of the most recent fact comes first); then the rule declared first; then the facts' ids,
// pattern by pattern in the order the rule writes them (not the network's join order, which the
// compiler chooses: ir/join_order.h).
// The order depends only on the facts and their tags, never on the history of matching, so every
// matcher and every run gives the same order.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include <boost/container/small_vector.hpp>

#include "detail/compiled_rules.h"
#include "detail/node_pool.h"
#include "detail/working_memory.h"

namespace fas {

// A rule with the facts of one match. Its facts' time tags, which order it, are read from the
// working memory when wanted, not kept: a fact's tag is fixed while it lives, and an activation
// lives no longer than its facts (an agenda of a million activations, a search's children copied
// at each node: half the size without them).
struct Activation {
  RuleId rule;
  std::int64_t priority = 1;
  boost::container::small_vector<FactId, 8> facts;  // per level; invalid at a `not`
  std::span<const std::uint16_t> written;            // the rule's level of each written pattern
};

// Builds the activation of `rule` for the facts of a match.
Activation make_activation(const CompiledRules& rs, RuleId rule, std::span<const FactId> facts);
// The same into `a`, reusing its storage, with `levels` facts left for the caller to write (a
// matcher copying its words in: the native module's matches).
void prepare_activation(Activation& a, const CompiledRules& rs, RuleId rule, std::size_t levels);
// The time tags of a's facts (there in wm), newest first, into `out` (room for a.facts.size());
// how many.
std::size_t newest_tags(const Activation& a, const WorkingMemory& wm, std::uint64_t* out);
// True when a fires before b (their facts there in wm).
bool fires_before(const Activation& a, const Activation& b, const WorkingMemory& wm);
// The same for a and b of one priority with the same tags: by rule, then facts.
bool fires_before_same_tags(const Activation& a, const Activation& b);

// What fires_before orders by first, made once an activation: the priority (biased so that it
// compares unsigned) and the six newest tags (0: none), each whole; greater fires first. Two keys
// decide a comparison unless two activations share their six newest facts (a rule's matches at
// one step of a chain run share the step's facts: Manners' find_seating matches share four of
// their five, and with two tags in the key fires_before was 9% of the run).
struct ActivationKey {
  static constexpr std::size_t kTags = 6;
  std::uint64_t priority;
  std::array<std::uint64_t, kTags> tags;
};
ActivationKey activation_key(const Activation& a, const WorkingMemory& wm);
// fires_before(x, y, wm), from their keys first.
bool fires_before(const ActivationKey& kx, const Activation& x, const ActivationKey& ky, const Activation& y, const WorkingMemory& wm);
// A list of activations put in fires_before's order, each one's key made once (what a matcher
// that keeps no agenda gives a search at each node). Its storage is reused from call to call.
class ActivationSort {
 public:
  void operator()(std::vector<Activation>& acts, const WorkingMemory& wm);

 private:
  std::vector<std::pair<ActivationKey, std::uint32_t>> keys_;
  std::vector<Activation> sorted_;
};

class Agenda {
 public:
  using Handle = std::uint32_t;
  // Ordered: the activations kept in order as they come and go (a chain run, the simulator: the
  // best one is read after every firing, of agendas of thousands). Flat: kept unordered and put in
  // order when read (the search: each node reads its whole agenda once, a few activations, and
  // between two reads several come and go, each of which cost a tree's insert or erase and
  // rebalancing). Both give the same order, the one fires_before defines.
  enum class Kind { Ordered, Flat };

  // The activations' facts are in `wm`, which orders them by their time tags.
  explicit Agenda(const WorkingMemory& wm, Kind kind = Kind::Ordered) : wm_(wm), kind_(kind) {}
  // The orders' comparator points back at this object.
  Agenda(const Agenda&) = delete;
  Agenda& operator=(const Agenda&) = delete;

  Handle add(Activation a, bool periodic);
  // The same, the activation of `rule` for the facts of a match built in its slot (as
  // make_activation builds it), reusing the slot's storage.
  Handle add(const CompiledRules& rs, RuleId rule, std::span<const FactId> facts, bool periodic);
  // The same, its `levels` facts written into the slot's activation by fill(FactId*) (a native
  // module's match, copied from the module's words with no list between: Manners 128 makes
  // 746,000).
  template <class Fill>
  Handle add(const CompiledRules& rs, RuleId rule, std::size_t levels, bool periodic, Fill fill) {
    Handle h = slot_for(periodic);
    prepare_activation(slots_[h].activation, rs, rule, levels);
    fill(slots_[h].activation.facts.data());
    return link(h, true);
  }
  void remove(Handle h);
  // An undo log's removal (a native matcher's under a search): the activation leaves its order
  // but keeps its slot and handle, until resume() puts it back as it was (no activation built
  // again) or remove() frees it.
  void suspend(Handle h);
  void resume(Handle h);
  // Refraction: a fired activation leaves the order but lives on (its match still holds) until
  // its match goes; it does not fire again.
  void retire(Handle h);
  [[nodiscard]] const Activation& get(Handle h) const { return slots_[h].activation; }

  // The ordinary (not unconditional) activations.
  [[nodiscard]] bool empty() const { return size() == 0; }
  [[nodiscard]] std::size_t size() const {
    return kind_ == Kind::Flat ? flat_.size() : order_.size() + stack_.size() - stack_gone_;
  }
  [[nodiscard]] std::optional<Handle> best() const;
  [[nodiscard]] std::vector<Handle> ordered() const;
  // The same, without building a list: f(handle) for each, in order.
  template <class F>
  void for_each_ordered(F&& f) const {
    if (kind_ == Kind::Ordered) {
      // The stack from its back and the tree, merged.
      auto s = stack_.rbegin();
      auto t = order_.begin();
      Before before{this};
      for (;;) {
        while (s != stack_.rend() && s->handle == kGone) ++s;
        if (s == stack_.rend() && t == order_.end()) return;
        if (t == order_.end() || (s != stack_.rend() && before(*s, *t))) f((s++)->handle);
        else f((t++)->handle);
      }
    }
    sorted_.assign(flat_.begin(), flat_.end());
    std::sort(sorted_.begin(), sorted_.end(), Before{this});
    for (const Entry& e : sorted_) f(e.handle);
  }
  template <class F>
  void for_each_periodic(F&& f) const {
    for (const Entry& e : periodic_) f(e.handle);
  }
  // The activations of unconditional rules, which fire at their periods, not from the agenda.
  [[nodiscard]] std::vector<Handle> periodic(RuleId rule) const;

 private:
  // An entry of an order: the activation's handle with its key (comparisons end at the key,
  // without reading the activations, but for ties).
  struct Entry {
    ActivationKey key;
    Handle handle;
  };
  struct Before {
    const Agenda* self;
    bool operator()(const Entry& a, const Entry& b) const;
  };
  // The orders' tree nodes come from this agenda's own pool and go back to it, so activations
  // coming and going at every search node allocate nothing once the pool has grown, and two
  // agendas in two threads share nothing.
  using Order = std::set<Entry, Before, NodeAllocator<Entry>>;
  struct Slot {
    Activation activation;
    Order::iterator at;  // its entry, erased without a search (valid while in a tree)
    std::uint32_t pos = 0;  // not periodic: its entry's place in flat_ (Flat) or stack_ (Ordered, in_stack)
    bool periodic = false;
    bool retired = false;
    bool in_stack = false;
  };
  [[nodiscard]] Entry entry(const Activation& a, Handle h) const;
  Handle slot_for(bool periodic);  // a free slot, marked for its order
  Handle link(Handle h, bool fresh);  // the slot's activation into its order (fresh: new in its slot)
  void unlink(Handle h);           // and out of it
  const WorkingMemory& wm_;
  std::vector<Slot> slots_;
  std::vector<Handle> free_;
  NodePool pool_;
  Kind kind_;
  // Ordered: an activation that goes before all of the stack's when it comes (most do: it has the
  // newest fact) is pushed on stack_, whose back is its best; the others go in the tree order_.
  // The best is the better of the two fronts. An entry leaving the stack from below its back is
  // marked gone (its handle kGone) and dropped when it reaches the back, or when gone entries
  // outnumber the others. So the common activation costs a comparison and a push, not a
  // tree's insert and rebalancing.
  static constexpr Handle kGone = 0xFFFFFFFFu;
  Order order_{Before{this}, NodeAllocator<Entry>(&pool_)};
  std::vector<Entry> stack_;
  std::size_t stack_gone_ = 0;
  void drop_gone();  // gone entries at the stack's back popped; all of them, when they are many
  std::vector<Entry> flat_;                                   // Flat: unordered
  std::vector<Entry> flat_keys_;                              // Flat: per slot, its entry (made by link() when it comes)
  mutable std::vector<Entry> sorted_;                         // Flat: scratch for reading in order
  Order periodic_{Before{this}, NodeAllocator<Entry>(&pool_)};  // both kinds (few; read by rule)
};

}  // namespace fas
