// IDA* (Korf 1985) with the enhancements of Reinefeld and Marsland (1994) the seed uses. The
// depth-first search runs on an explicit stack of frames, so a schedule of any length (100,000
// firings and more) needs no machine stack. One object is one search's state (environment,
// estimator, transposition table, frames): the serial search is one, a parallel search
// (search/parallel.h) one per thread and one more that splits the tree among them.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <set>
#include <unordered_map>

#include "detail/search.h"
#include "engine/environment.h"
#include "search/budget.h"
#include "search/commute.h"
#include "search/dive.h"
#include "search/estimator.h"
#include "search/symmetry.h"
#include "search/transposition_table.h"

namespace fas::search {

constexpr Time kInf = Time::infinity();
constexpr Time kNotComputed = Time::ticks(-1);  // no time is negative

// What the searches of one parallel search share: when it started and the nodes counted against
// its budget, and a request to stop (a schedule found, a budget spent).
struct SharedSearch {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::atomic<std::uint64_t> nodes{0};
  std::atomic<bool> stop{false};
};

// A node below the root, by the child taken at each depth: its position in the frame's order
// (the order's size: the time update). The same environment gives the same order, so a search
// of the same rule set finds the node again. With it, the commuting reduction's sleep set there
// (by fact fields), so that its subtree is searched as the serial search would.
struct NodePath {
  std::vector<std::uint32_t> path;
  std::vector<PortableFootprint> sleep;
};

class IdaStar {
 public:
  // A parallel search's threads share `shared` and the lead's table (`table`).
  IdaStar(const CompiledRules& rs, const SearchOptions& o, SharedSearch* shared = nullptr,
          TranspositionTable* table = nullptr)
      : rs_(rs), o_(o), env_(rs, o.match, Trail::On, o.start),
        estimator_(rs), own_tt_(o.trans && !table ? o.tt_mb : 0), tt_(table ? *table : own_tt_),
        budget_(o_, shared ? shared->start : std::chrono::steady_clock::now()),
        commute_(o.commute), shared_(shared) {
    if (o.symmetry) symmetry_.emplace(rs);
    if (!estimator_.zero()) env_.track(estimator_);  // the zero estimate counts nothing
    push_path(state());
  }

  // The first dive under a budget (none without one).
  DiveResult first_dive() {
    DiveResult first;
    if (budget_.any_limit()) {
      first = dive(rs_, o_, budget_, o_.max_nodes / 4, o_.time_limit / 4);
      stats_.dive_expanded = first.expanded;
    }
    return first;
  }

  // The serial search.
  SearchResult run() {
    // Under a budget, a first schedule before the iterations: the answer if the budget ends
    // them, and the bound at which they can stop. A quarter of each limit at most.
    DiveResult first = first_dive();
    Time bound = h();
    bound_ = bound;
    while (!budget_.spent(stats_.expanded + stats_.dive_expanded)) {
      bound_ = bound;
      if (first.found && bound >= first.makespan) break;  // nothing shorter than the dive's
      ++stats_.iterations;
      Time t = search(bound);
      if (found_ || stop_) break;
      if (!t.finite()) break;  // nothing beyond the bound: no schedule at all
      bound = t;
    }
    return result(std::move(first), found_, best_time_, best_, budget_.stopped_by());
  }

  // The answer: the schedule found at the bound reached (`found`), else the dive's (proven when
  // the bound reached its makespan), else none; with the statistics so far.
  SearchResult result(DiveResult first, bool found, Time best_time, const std::vector<PlanStep>& best,
                      const std::string& stopped_by) {
    SearchResult r;
    r.stopped_by = stopped_by;
    Proof proven = o_.wait ? Proof::Optimal : Proof::OptimalNondelay;
    if (found) {
      r.found = true;
      r.proof = proven;
      r.makespan = best_time;
      r.schedule = best;
      r.lower_bound = best_time;
      r.stopped_by.clear();
    } else if (first.found) {
      r.found = true;
      r.makespan = first.makespan;
      r.schedule = std::move(first.schedule);
      r.lower_bound = std::min(bound_, first.makespan);
      if (bound_ >= first.makespan) {
        r.proof = proven;
        r.lower_bound = first.makespan;
        r.stopped_by.clear();
      }
    } else {
      r.lower_bound = bound_;
    }
    if (o_.on_progress_end) o_.on_progress_end();
    stats_.seconds = budget_.seconds();
    r.stats = stats_;
    r.deepest = std::move(deepest_);
    return r;
  }

  // For a parallel search (search/parallel.cpp). The root's estimate, the first bound.
  [[nodiscard]] Time root_bound() const { return h(); }
  // The tree within `bound` down to depth `cut`: the nodes there (paths) into `items`, not
  // searched; the least f beyond the bound met above them is returned. The goal met above the
  // cut is found (found()). Nothing goes into the transposition table (the items' values are
  // not known here).
  Time frontier(Time bound, std::size_t cut, std::vector<NodePath>& items) {
    cut_ = cut;
    items_ = &items;
    item_states_.clear();
    Time t = search(bound);
    cut_ = SIZE_MAX;
    items_ = nullptr;
    return t;
  }
  // One IDA* iteration of the subtree at `path` (from frontier()): the least f beyond the bound
  // (kInf: none), or the goal's f when found.
  Time search_item(const NodePath& item, Time bound) {
    depth_ = 0;
    if (std::optional<Time> leaf = enter(bound, state())) return *leaf;
    for (std::size_t k = 0; k < item.path.size(); ++k) {
      Frame& fr = frame();
      fr.next = item.path[k];
      if (!next_child(fr)) return kInf;  // not the tree frontier() saw: cannot happen
      if (k + 1 == item.path.size() && commute_) {
        std::vector<Footprint>& sleep = frame_at(depth_ + 1).sleep;
        sleep.clear();
        for (const PortableFootprint& p : item.sleep)
          if (!sleep.emplace_back().assign(p, env_.facts())) sleep.pop_back();
      }
      StateKey key = state();
      frame_at(depth_ + 1).entry_f = kInf;
      if (o_.cycle && on_path(key)) {
        unwind();
        return kInf;
      }
      push_path(key);
      ++depth_;
      if (std::optional<Time> leaf = enter(bound, key)) {
        unwind();
        return *leaf;
      }
    }
    Time t = dfs(bound, item.path.size());
    unwind();
    return t;
  }
  [[nodiscard]] bool found() const { return found_; }
  [[nodiscard]] bool stopped() const { return stop_; }
  [[nodiscard]] Time best_time() const { return best_time_; }
  [[nodiscard]] const std::vector<PlanStep>& best() const { return best_; }
  [[nodiscard]] const std::string& stopped_by() const { return budget_.stopped_by(); }
  [[nodiscard]] SearchStats& stats() { return stats_; }
  [[nodiscard]] DeepestState& deepest() { return deepest_; }
  [[nodiscard]] Budget& budget() { return budget_; }
  [[nodiscard]] TranspositionTable& table() { return tt_; }
  void set_bound_reached(Time b) { bound_ = b; }
  // One whole IDA* iteration, as run() does them.
  Time iterate(Time bound) { return search(bound); }

 private:
  // Kept from the environment's deltas (estimator_test checks it against a recount).
  Time h() const { return estimator_.current(); }

  bool over_budget() {
    std::uint64_t nodes = stats_.expanded + stats_.dive_expanded;
    if (shared_) {
      if (shared_->stop.load(std::memory_order_relaxed)) return true;
      nodes = shared_->nodes.fetch_add(1, std::memory_order_relaxed) + 1;
    }
    if (budget_.spent(nodes)) {
      if (shared_) shared_->stop.store(true, std::memory_order_relaxed);
      return true;
    }
    if (o_.on_progress && (stats_.expanded & 4095) == 0) {
      double s = budget_.seconds();
      if (s >= next_progress_) {
        o_.on_progress(SearchProgress{stats_.iterations, bound_, stats_.expanded, s});
        next_progress_ = s + 1;
      }
    }
    return false;
  }

  // A state as Cycle and Trans know it: its hash (cut to key_bits for the collision tests) and
  // its second, independent hash. Equal keys with different checks are a collision. Under the
  // symmetry reduction, those of its canonical image: mirrored states are one state.
  struct StateKey {
    std::uint64_t key = 0, check = 0;
  };
  StateKey state() {
    StateKey k{env_.hash(), env_.check()};
    if (symmetry_) {
      Symmetry::Key c = symmetry_->canonical(env_);
      k = {c.hash, c.check};
    }
    if (o_.key_bits < 64) k.key &= (std::uint64_t{1} << o_.key_bits) - 1;
    return k;
  }

  // The states on the path from the root, for Cycle: a scan of the first few (the usual depth),
  // a hash map past them, so that a deep path costs no more a node than a shallow one.
  static constexpr std::size_t kScanned = 64;
  void push_path(StateKey s) {
    if (path_states_.size() >= kScanned) deep_path_.emplace(s.key, s.check);
    path_states_.push_back(s);
  }
  void pop_path() {
    StateKey s = path_states_.back();
    path_states_.pop_back();
    if (path_states_.size() >= kScanned) {
      auto [first, last] = deep_path_.equal_range(s.key);
      for (auto it = first; it != last; ++it)
        if (it->second == s.check) {
          deep_path_.erase(it);
          break;
        }
    }
  }
  bool on_path(StateKey s) {
    std::size_t n = std::min(path_states_.size(), kScanned);
    bool found = false;
    for (std::size_t i = 0; i < n && !found; ++i)
      if (path_states_[i].key == s.key) {
        if (path_states_[i].check == s.check) found = true;
        else ++stats_.hash_collisions;
      }
    auto [first, last] = deep_path_.equal_range(s.key);
    for (auto it = first; it != last && !found; ++it) {
      if (it->second == s.check) found = true;
      else ++stats_.hash_collisions;
    }
    return found;
  }

  // One depth of the search, kept from node to node so that expanding a node allocates nothing
  // once the buffers have grown: the children, their order, where the loop over them is, the
  // firing that made the child now being searched (its actions go into the schedule if it
  // succeeds), and the commuting reduction's sleep set (set by the parent) and searched siblings.
  struct Frame {
    std::vector<Activation> acts;
    std::vector<std::pair<Time, std::size_t>> order;  // f of the child (kNotComputed), index
    std::vector<char> skip;
    std::vector<Footprint> sleep, done;
    Footprint fp;
    EvaluatedFiring fired;
    // Per child whose f was computed (its `order` entry not kNotComputed), its firing as that
    // evaluated it: firing the child applies it, without evaluating it again. Grows only, so
    // the firings' buffers are kept from node to node.
    std::vector<EvaluatedFiring> evals;
    RuleId rule;  // invalid while the child is a time update
    Time time;    // g of this node
    Time entry_f = kInf;  // f of this node when it was entered (kInf: pruned as a cycle)
    StateKey state;
    std::size_t next = 0;  // the next entry of `order` to search
    std::uint32_t pos = 0;  // the entry of `order` now searched (its size: the time update)
    bool waited = false;   // the time update has been searched
    Time least = kInf;     // the least f beyond the bound below this node so far
    Environment::Mark mark = 0;  // the environment before the child now searched
  };

  // (The frames there inline, their growth out of line: a node asks for frames five times, and
  // the loop in each call was 2% of a native node.)
  Frame& frame_at(std::size_t d) {
    if (d < frames_.size()) [[likely]]
      return *frames_[d];
    return grow_frames(d);
  }
  [[gnu::noinline]] Frame& grow_frames(std::size_t d) {
    while (d >= frames_.size()) frames_.push_back(std::make_unique<Frame>());
    return *frames_[d];
  }
  Frame& frame() { return frame_at(depth_); }

  // f of the child fr.acts[i] makes: firing it changes no time, only which facts are held (its
  // adds count at once, arrived or on their way), so the counts give it without firing.
  Time child_f(Frame& fr, std::size_t i) {
    if (fr.evals.size() < fr.acts.size()) fr.evals.resize(fr.acts.size());
    env_.evaluate(fr.acts[i], fr.evals[i]);
    return env_.time() + estimator_.after(env_.facts(), fr.evals[i]);
  }

  // The schedule of the path to the current node: the firings of the frames above it.
  void record_path() {
    best_.clear();
    for (std::size_t d = 0; d < depth_; ++d)
      if (const Frame& fr = *frames_[d]; fr.rule.valid()) best_.push_back(PlanStep{fr.time, fr.rule, fr.fired.actions.vectors(), fr.fired.delay});
  }

  // Enters the node now current at depth_, whose state() is `key`: its value when it is a leaf
  // (beyond the bound, the goal, a transposition, the budget's end), else nothing, its frame
  // ready to search children.
  std::optional<Time> enter(Time bound, StateKey key) {
    if (over_budget()) {
      stop_ = true;
      return kInf;
    }
    ++stats_.expanded;
    Time g = env_.time();
    Time f = g + h();
    Frame& fr = frame();  // each frame its own allocation: deeper frames never move this one
    fr.entry_f = f;
    if (f > bound) return f;
    if (depth_ > deepest_.depth || !deepest_kept_) keep_deepest();
    if (env_.goal_holds()) {
      found_ = true;
      best_time_ = g;
      record_path();
      return f;
    }
    fr.state = key;
    if (o_.trans)
      if (std::optional<Time> next = tt_.lookup(fr.state.key, fr.state.check, bound - g, stats_.hash_collisions)) {
        ++stats_.tt_hits;
        return *next;
      }
    fr.time = g;
    fr.next = 0;
    fr.waited = false;
    fr.least = kInf;
    env_.activations(fr.acts);
    fr.order.clear();
    for (std::size_t i = 0; i < fr.acts.size(); ++i) fr.order.emplace_back(kNotComputed, i);
    fr.skip.assign(fr.acts.size(), 0);
    if (symmetry_ && !commute_) stats_.symmetry_prunes += symmetry_->prune(env_, fr.acts, fr.skip);
    fr.done.clear();
    bool sort = o_.sort && !estimator_.zero() && fr.acts.size() > 1;
    if (sort)
      for (auto& [f_child, i] : fr.order) f_child = child_f(fr, i);
    if (commute_) wake_or_skip(fr, bound);
    if (sort)
      // Sort: the children by f, the least first (ties keep the agenda's order).
      std::stable_sort(fr.order.begin(), fr.order.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return std::nullopt;
  }

  // Applies the next child of the current frame to the environment; false when none is left.
  bool next_child(Frame& fr) {
    while (fr.next < fr.order.size()) {
      fr.pos = static_cast<std::uint32_t>(fr.next);
      auto [f_child, i] = fr.order[fr.next++];
      if (fr.skip[i]) continue;
      const Activation& a = fr.acts[i];
      fr.rule = a.rule;
      fr.mark = env_.mark();
      if (commute_) fr.fp.assign(rs_, env_.facts(), a);
      if (f_child != kNotComputed) {
        // Evaluated for its f, in this same environment (the siblings before it undone).
        std::swap(fr.fired, fr.evals[i]);
        env_.apply(a, fr.fired);
      } else {
        env_.fire(a, fr.fired);
      }
      if (commute_) {
        fr.fp.set_adds(fr.fired);
        Frame& next = frame_at(depth_ + 1);
        next.sleep.clear();
        for (const Footprint& z : fr.sleep)
          if (commute(z, fr.fp)) next.sleep.push_back(z);
        for (const Footprint& z : fr.done)
          if (commute(z, fr.fp)) next.sleep.push_back(z);
      }
      return true;
    }
    if (fr.waited || !(fr.acts.empty() || o_.wait)) return false;
    fr.waited = true;
    fr.pos = static_cast<std::uint32_t>(fr.order.size());
    fr.rule = RuleId();
    fr.mark = env_.mark();
    if (!env_.advance()) return false;
    frame_at(depth_ + 1).sleep.clear();  // a new instant: nothing asleep
    return true;
  }

  // A child of the current frame has been searched to `t`: undo it and fold its value in.
  void child_done(Frame& fr, Time t, Time bound) {
    env_.undo(fr.mark);
    fr.least = std::min(fr.least, t);
    // A sibling searched from within the bound puts to sleep, in the later siblings' subtrees,
    // the orders that would reach its states again.
    if (commute_ && fr.rule.valid() && frame_at(depth_ + 1).entry_f <= bound) fr.done.push_back(fr.fp);
  }

  // One IDA* iteration: the least f beyond `bound` (kInf: none), or the goal's f when found.
  Time search(Time bound) {
    depth_ = 0;
    if (std::optional<Time> leaf = enter(bound, state())) return *leaf;
    return dfs(bound, 0);
  }

  // The search below the node entered at depth `base` (its frame ready): its value.
  Time dfs(Time bound, std::size_t base) {
    for (;;) {
      Frame& fr = frame();
      if (!next_child(fr)) {
        // Every child searched: this node's value goes to its parent.
        if (o_.trans && !items_) tt_.store(fr.state.key, fr.state.check, bound - fr.time, fr.least);
        Time t = fr.least;
        if (depth_ == base) return t;
        --depth_;
        pop_path();
        child_done(frame(), t, bound);
        continue;
      }
      ++stats_.generated;
      StateKey key = state();
      frame_at(depth_ + 1).entry_f = kInf;
      if (o_.cycle && on_path(key)) {
        ++stats_.cycle_prunes;
        child_done(fr, kInf, bound);
        continue;
      }
      push_path(key);
      ++depth_;
      std::optional<Time> leaf = enter(bound, key);
      if (!leaf && depth_ == cut_ && !item_states_.insert({frame().state.key, frame().state.check}).second) {
        // frontier(): the same state (or, under the symmetry reduction, its mirror image) at the
        // same time as an item before: the same subtree value, searched once.
        leaf = kInf;
      } else if (!leaf && depth_ == cut_) {
        // frontier(): the node is an item, its value for the searches of the items to find.
        NodePath& item = items_->emplace_back();
        for (std::size_t d = 0; d < depth_; ++d) item.path.push_back(frames_[d]->pos);
        for (const Footprint& z : frame().sleep) item.sleep.push_back(z.portable(env_.facts()));
        leaf = kInf;
      }
      if (!leaf) continue;
      if (found_ || stop_) {
        unwind();
        return *leaf;
      }
      --depth_;
      pop_path();
      child_done(frame(), *leaf, bound);
    }
  }

  // A copy of the state at a new greatest depth. The copies cost the depth times the state's
  // size at most; past a budget of values copied the last copy stays (its depth is told).
  void keep_deepest() {
    const WorkingMemory& wm = env_.facts();
    if (deepest_copied_ + wm.size() > kDeepestCopyBudget && deepest_kept_) return;
    deepest_kept_ = true;
    deepest_.depth = depth_;
    deepest_.time = env_.time();
    deepest_.facts.clear();
    for (FactId id : wm.by_tag()) {
      auto fields = wm.fields(id);
      deepest_.facts.emplace_back(fields.begin(), fields.end());
    }
    deepest_copied_ += wm.size();
  }
  static constexpr std::size_t kDeepestCopyBudget = std::size_t{1} << 24;

  // Back to the root, undoing the path (after the goal or the budget's end).
  void unwind() {
    while (depth_ > 0) {
      --depth_;
      pop_path();
      env_.undo(frame().mark);
    }
  }

  // The commuting reduction at one node: an activation asleep here is skipped when its child is
  // within the bound (the same environment is searched along the order put first); when its
  // child is beyond the bound, it wakes up (searched as any child, and no longer asleep below),
  // so that a bound cut on the order put first never hides the other order.
  void wake_or_skip(Frame& fr, Time bound) {
    if (fr.sleep.empty()) return;
    for (auto& [f_child, index] : fr.order) {
      std::size_t i = index;  // a structured binding cannot be captured before clang 16
      auto z = std::find_if(fr.sleep.begin(), fr.sleep.end(), [&](const Footprint& s) { return s.same(fr.acts[i]); });
      if (z == fr.sleep.end()) continue;
      if (f_child == kNotComputed) f_child = child_f(fr, i);
      if (f_child <= bound) {
        fr.skip[i] = 1;
        ++stats_.commute_prunes;
      } else {
        fr.sleep.erase(z);
      }
    }
  }

  const CompiledRules& rs_;
  SearchOptions o_;
  Environment env_;
  Estimator estimator_;
  TranspositionTable own_tt_;
  TranspositionTable& tt_;
  Budget budget_;
  SearchStats stats_;
  std::vector<std::unique_ptr<Frame>> frames_;  // by depth (a deque's indexing was 1.5% of a node)
  std::size_t depth_ = 0;
  std::vector<PlanStep> best_;
  std::vector<StateKey> path_states_;
  std::unordered_multimap<std::uint64_t, std::uint64_t> deep_path_;  // key -> check, past kScanned
  Time best_time_;
  Time bound_;
  double next_progress_ = 1;
  bool found_ = false, stop_ = false;
  bool commute_;  // the commuting reduction, off with the symmetry reduction (search/symmetry.h)
  std::optional<Symmetry> symmetry_;
  SharedSearch* shared_;  // a parallel search's, or none
  std::size_t cut_ = SIZE_MAX;  // frontier(): the items' depth
  std::vector<NodePath>* items_ = nullptr;
  std::set<std::pair<std::uint64_t, std::uint64_t>> item_states_;  // frontier(): the items' keys
  DeepestState deepest_;
  std::size_t deepest_copied_ = 0;
  bool deepest_kept_ = false;  // the root's copy is made (an empty state list is a copy too)
};


}  // namespace fas::search
