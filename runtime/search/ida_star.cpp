// IDA* (Korf 1985) with the enhancements of Reinefeld and Marsland (1994) the seed uses.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_set>

#include "fas/search.h"
#include "search/commute.h"
#include "search/environment.h"
#include "search/estimator.h"

namespace fas {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

// A direct-mapped table: each entry remembers that a state was searched to a slack (bound - g)
// without reaching the goal, and the least f beyond the bound met below it. Replacement: always
// (the newest search is the one most likely to meet the state again).
class TranspositionTable {
 public:
  explicit TranspositionTable(std::size_t mb) {
    std::size_t n = 1;
    while ((n * 2) * sizeof(Entry) <= mb * 1024 * 1024) n *= 2;
    entries_.assign(n, Entry{});
  }
  const double* lookup(std::uint64_t key, double slack) const {
    const Entry& e = entries_[key & (entries_.size() - 1)];
    return e.key == key && e.used && e.slack >= slack ? &e.next_f : nullptr;
  }
  void store(std::uint64_t key, double slack, double next_f) {
    entries_[key & (entries_.size() - 1)] = Entry{key, slack, next_f, true};
  }

 private:
  struct Entry {
    std::uint64_t key = 0;
    double slack = 0;
    double next_f = 0;
    bool used = false;
  };
  std::vector<Entry> entries_;
};

class IdaStar {
 public:
  IdaStar(const RuleSet& rs, const SearchOptions& o)
      : rs_(rs), o_(o), env_(rs, o.naive ? search::MatchKind::Naive : search::MatchKind::Incremental),
        estimator_(rs), tt_(o.trans ? o.tt_mb : 0), start_(std::chrono::steady_clock::now()) {}

  SearchResult run() {
    SearchResult r;
    env_.track(estimator_);
    path_states_.push_back(env_.hash());
    double bound = h();
    while (!stop_) {
      ++stats_.iterations;
      bound_ = bound;
      double t = dfs(bound);
      if (found_) break;
      if (!std::isfinite(t)) break;  // nothing beyond the bound: no schedule at all
      bound = t;
    }
    if (found_) {
      r.found = true;
      r.optimal = true;
      r.makespan = best_time_;
      r.schedule = best_;
    }
    r.stopped_by = stopped_by_;
    if (o_.on_progress_end) o_.on_progress_end();
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (!found_ && stop_) fallback(r);  // its time is not in the IDA* statistics
    r.stats = stats_;
    return r;
  }

 private:
  // Kept from the environment's deltas (estimator_test checks it against a recount).
  double h() const { return estimator_.current(); }

  bool over_budget() {
    if (o_.max_nodes && stats_.expanded >= o_.max_nodes) stopped_by_ = "max-nodes";
    if ((stats_.expanded & 4095) == 0 && (o_.time_limit > 0 || o_.on_progress)) {
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (o_.time_limit > 0 && s > o_.time_limit) stopped_by_ = "time-limit";
      if (o_.on_progress && s >= next_progress_) {
        o_.on_progress(SearchProgress{stats_.iterations, bound_, stats_.expanded, s});
        next_progress_ = s + 1;
      }
    }
    return !stopped_by_.empty();
  }

  bool on_path(std::uint64_t key) const {
    for (std::uint64_t k : path_states_)
      if (k == key) return true;
    return false;
  }

  // What one depth of the search needs, kept from node to node so that expanding a node
  // allocates nothing once the buffers have grown: the children, their order, the firing that
  // made the child now being searched (its actions go into the schedule if it succeeds), and
  // the commuting reduction's sleep set (set by the parent) and searched siblings.
  struct Frame {
    std::vector<Activation> acts;
    std::vector<std::pair<double, std::size_t>> order;  // f of the child (NaN: not computed), index
    std::vector<char> skip;
    std::vector<search::Footprint> sleep, done;
    search::Footprint fp;
    EvaluatedFiring fired;
    RuleId rule;  // invalid while the child is a time update
    double time = 0;
    double entry_f = kInf;  // f of this node when it was entered (kInf: pruned as a cycle)
  };

  Frame& frame_at(std::size_t d) {
    while (d >= frames_.size()) frames_.emplace_back();
    return frames_[d];
  }
  Frame& frame() { return frame_at(depth_); }

  // f of the child `a` makes: firing it changes no time, only which facts are held (its adds
  // count at once, arrived or on their way), so the counts give it without firing.
  double child_f(const Activation& a, EvaluatedFiring& scratch) {
    evaluate_firing(rs_, env_.facts(), a, scratch);
    return env_.time() + estimator_.after(env_.facts(), scratch);
  }

  // The schedule of the path to the current node: the firings of the frames above it.
  void record_path() {
    best_.clear();
    for (std::size_t d = 0; d < depth_; ++d)
      if (frames_[d].rule.valid())
        best_.push_back(ScheduleStep{frames_[d].time, frames_[d].rule, frames_[d].fired.actions, frames_[d].fired.delay});
  }

  // One child: the environment after `apply`, searched one depth down, then undone.
  template <class Apply>
  double child(double bound, Apply&& apply) {
    search::Environment::Mark m = env_.mark();
    if (!apply()) return kInf;
    ++stats_.generated;
    double t = kInf;
    std::uint64_t key = env_.hash();
    frame_at(depth_ + 1).entry_f = kInf;
    if (o_.cycle && on_path(key)) {
      ++stats_.cycle_prunes;
    } else {
      path_states_.push_back(key);
      ++depth_;
      t = dfs(bound);
      --depth_;
      path_states_.pop_back();
    }
    env_.undo(m);
    return t;
  }

  double dfs(double bound) {
    ++stats_.expanded;
    double g = env_.time();
    double f = g + h();
    frame().entry_f = f;
    if (f > bound) return f;
    if (env_.goal_holds()) {
      found_ = true;
      best_time_ = g;
      record_path();
      return f;
    }
    if (over_budget()) {
      stop_ = true;
      return kInf;
    }
    std::uint64_t key = env_.hash();
    if (o_.trans)
      if (const double* next = tt_.lookup(key, bound - g)) {
        ++stats_.tt_hits;
        return *next;
      }
    Frame& fr = frame();  // a deque: deeper frames never move this one
    fr.time = g;
    env_.activations(fr.acts);
    fr.order.clear();
    for (std::size_t i = 0; i < fr.acts.size(); ++i) fr.order.emplace_back(kNotComputed, i);
    fr.skip.assign(fr.acts.size(), 0);
    fr.done.clear();
    if (o_.sort && !estimator_.zero() && fr.acts.size() > 1)
      for (auto& [f_child, i] : fr.order) f_child = child_f(fr.acts[i], fr.fired);
    if (o_.commute) wake_or_skip(fr, bound);
    if (o_.sort && !estimator_.zero() && fr.acts.size() > 1)
      // Sort: the children by f, the least first (ties keep the agenda's order).
      std::stable_sort(fr.order.begin(), fr.order.end(), [](auto& a, auto& b) { return a.first < b.first; });
    double least = kInf;
    for (const auto& [f_child, i] : fr.order) {
      if (fr.skip[i]) continue;
      const Activation& a = fr.acts[i];
      fr.rule = a.rule;
      if (o_.commute) fr.fp.assign(rs_, env_.facts(), a);
      double t = child(bound, [&] {
        env_.fire(a, fr.fired);
        if (o_.commute) {
          fr.fp.set_adds(fr.fired);
          Frame& next = frame_at(depth_ + 1);
          next.sleep.clear();
          for (const search::Footprint& z : fr.sleep)
            if (search::commute(z, fr.fp)) next.sleep.push_back(z);
          for (const search::Footprint& z : fr.done)
            if (search::commute(z, fr.fp)) next.sleep.push_back(z);
        }
        return true;
      });
      if (found_ || stop_) return t;
      least = std::min(least, t);
      // A sibling searched from within the bound puts to sleep, in the later siblings' subtrees,
      // the orders that would reach its states again.
      if (o_.commute && frame_at(depth_ + 1).entry_f <= bound) fr.done.push_back(fr.fp);
    }
    if (fr.acts.empty() || o_.wait) {
      fr.rule = RuleId();
      double t = child(bound, [&] {
        frame_at(depth_ + 1).sleep.clear();  // a new instant: nothing asleep
        return env_.advance();
      });
      if (found_ || stop_) return t;
      least = std::min(least, t);
    }
    if (o_.trans) tt_.store(key, bound - g, least);
    return least;
  }

  // The commuting reduction at one node: an activation asleep here is skipped when its child is
  // within the bound (the same environment is searched along the order put first); when its
  // child is beyond the bound, it wakes up (searched as any child, and no longer asleep below),
  // so that a bound cut on the order put first never hides the other order.
  void wake_or_skip(Frame& fr, double bound) {
    if (fr.sleep.empty()) return;
    for (auto& [f_child, i] : fr.order) {
      auto z = std::find_if(fr.sleep.begin(), fr.sleep.end(), [&](const search::Footprint& s) { return s.same(fr.acts[i]); });
      if (z == fr.sleep.end()) continue;
      if (std::isnan(f_child)) f_child = child_f(fr.acts[i], fr.fired);
      if (f_child <= bound) {
        fr.skip[i] = 1;
        ++stats_.commute_prunes;
      } else {
        fr.sleep.erase(z);
      }
    }
  }

  // When a budget ends the search first: depth-first searches that take the least f first and
  // backtrack out of dead ends, never entering an environment twice, under a bound on f that
  // starts a quarter above the last threshold and grows by half each time, for at most
  // kFallbackNodes expansions in all. Its schedule, if it reaches the goal, is not proven optimal.
  static constexpr std::uint64_t kFallbackNodes = 1000000;

  void fallback(SearchResult& r) {
    search::Environment env(rs_, search::MatchKind::Incremental);
    search::Estimator est(rs_);
    env.track(est);
    std::unordered_set<std::uint64_t> seen;
    std::vector<ScheduleStep> path;
    std::uint64_t budget = kFallbackNodes;
    double limit = 0;
    bool cut = false;
    auto dive = [&](auto&& self) -> bool {
      if (env.time() + est.current() > limit) {
        cut = true;
        return false;
      }
      if (env.goal_holds()) {
        r.found = true;
        r.makespan = env.time();
        r.schedule = path;
        return true;
      }
      if (budget == 0 || !seen.insert(env.hash()).second) return false;
      --budget;
      std::vector<Activation> acts;
      env.activations(acts);
      std::vector<std::pair<double, std::size_t>> order;
      EvaluatedFiring e;
      for (std::size_t i = 0; i < acts.size(); ++i) {
        search::Environment::Mark m = env.mark();
        env.fire(acts[i], e);
        order.emplace_back(env.time() + est.current(), i);
        env.undo(m);
      }
      std::stable_sort(order.begin(), order.end(), [](auto& a, auto& b) { return a.first < b.first; });
      for (auto [f, i] : order) {
        search::Environment::Mark m = env.mark();
        ScheduleStep step{env.time(), acts[i].rule, {}, 0};
        env.fire(acts[i], e);
        step.actions = e.actions;
        step.duration = e.delay;
        path.push_back(std::move(step));
        if (self(self)) return true;
        path.pop_back();
        env.undo(m);
      }
      if (acts.empty()) {
        search::Environment::Mark m = env.mark();
        if (env.advance() && self(self)) return true;
        env.undo(m);
      }
      return false;
    };
    for (limit = std::max(bound_, 1.0) * 1.25; budget > 0; limit *= 1.5) {
      seen.clear();
      cut = false;
      if (dive(dive) || !cut) return;  // found, or nothing lies beyond any bound
    }
  }

  const RuleSet& rs_;
  SearchOptions o_;
  search::Environment env_;
  search::Estimator estimator_;
  TranspositionTable tt_;
  std::chrono::steady_clock::time_point start_;
  SearchStats stats_;
  std::deque<Frame> frames_;
  std::size_t depth_ = 0;
  std::vector<ScheduleStep> best_;
  std::vector<std::uint64_t> path_states_;
  double best_time_ = 0;
  double bound_ = 0, next_progress_ = 1;
  bool found_ = false, stop_ = false;
  std::string stopped_by_;
};

}  // namespace

SearchResult plan_schedule(const RuleSet& rs, const SearchOptions& options) { return IdaStar(rs, options).run(); }

}  // namespace fas
