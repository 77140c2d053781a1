// IDA* (Korf 1985) with the enhancements of Reinefeld and Marsland (1994) the seed uses.
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>

#include "fas/search.h"
#include "search/environment.h"
#include "search/estimator.h"

namespace fas {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
    path_states_.push_back(env_.hash());
    double bound = h();
    while (!stop_) {
      ++stats_.iterations;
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
    } else if (stop_) {
      greedy(r);
    }
    r.stopped_by = stopped_by_;
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    r.stats = stats_;
    return r;
  }

 private:
  double h() const { return estimator_.estimate(env_.facts(), env_.pending_facts()); }

  bool over_budget() {
    if (o_.max_nodes && stats_.expanded >= o_.max_nodes) stopped_by_ = "max-nodes";
    else if (o_.time_limit > 0 && (stats_.expanded & 1023) == 0 &&
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > o_.time_limit)
      stopped_by_ = "time-limit";
    return !stopped_by_.empty();
  }

  bool on_path(std::uint64_t key) const {
    for (std::uint64_t k : path_states_)
      if (k == key) return true;
    return false;
  }

  // What one depth of the search needs, kept from node to node so that expanding a node
  // allocates nothing once the buffers have grown: the children, their order, and the firing
  // that made the child now being searched (its actions go into the schedule if it succeeds).
  struct Frame {
    std::vector<Activation> acts;
    std::vector<std::pair<double, std::size_t>> order;
    EvaluatedFiring fired;
    RuleId rule;  // invalid while the child is a time update
    double time = 0;
  };

  Frame& frame() {
    if (depth_ >= frames_.size()) frames_.emplace_back();
    return frames_[depth_];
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
    for (std::size_t i = 0; i < fr.acts.size(); ++i) fr.order.emplace_back(0.0, i);
    if (o_.sort && !estimator_.zero() && fr.acts.size() > 1) {
      // Sort: the children by f, the least first (ties keep the agenda's order).
      for (auto& [f_child, i] : fr.order) {
        search::Environment::Mark m = env_.mark();
        env_.fire(fr.acts[i], fr.fired);
        f_child = env_.time() + h();
        env_.undo(m);
      }
      std::stable_sort(fr.order.begin(), fr.order.end(), [](auto& a, auto& b) { return a.first < b.first; });
    }
    double least = kInf;
    for (const auto& [f_child, i] : fr.order) {
      const Activation& a = fr.acts[i];
      fr.rule = a.rule;
      double t = child(bound, [&] {
        env_.fire(a, fr.fired);
        return true;
      });
      if (found_ || stop_) return t;
      least = std::min(least, t);
    }
    if (fr.acts.empty() || o_.wait) {
      fr.rule = RuleId();
      double t = child(bound, [&] { return env_.advance(); });
      if (found_ || stop_) return t;
      least = std::min(least, t);
    }
    if (o_.trans) tt_.store(key, bound - g, least);
    return least;
  }

  // When a budget ends the search first: the schedule of following the agenda, if it reaches
  // the goal (not proven optimal).
  void greedy(SearchResult& r) {
    search::Environment env(rs_, search::MatchKind::Incremental);
    std::vector<ScheduleStep> steps;
    for (std::size_t n = 0; n < 1000000; ++n) {
      if (env.goal_holds()) {
        r.found = true;
        r.makespan = env.time();
        r.schedule = std::move(steps);
        return;
      }
      std::vector<Activation> acts;
      env.activations(acts);
      if (acts.empty()) {
        if (!env.advance()) return;
        continue;
      }
      EvaluatedFiring e;
      ScheduleStep s{env.time(), acts[0].rule, {}, 0};
      env.fire(acts[0], e);
      s.actions = e.actions;
      s.duration = e.delay;
      steps.push_back(std::move(s));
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
  bool found_ = false, stop_ = false;
  std::string stopped_by_;
};

}  // namespace

SearchResult plan_schedule(const RuleSet& rs, const SearchOptions& options) { return IdaStar(rs, options).run(); }

}  // namespace fas
