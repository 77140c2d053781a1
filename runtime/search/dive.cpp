#include "search/dive.h"

#include <algorithm>
#include <random>
#include <unordered_set>

#include "detail/fact_list.h"
#include "engine/environment.h"
#include "search/estimator.h"

namespace fas::search {

namespace {

// One environment on the dive's path: its children in the order they are tried.
struct Level {
  std::vector<Activation> acts;
  std::vector<std::pair<Time, std::size_t>> order;  // f of the child, index into acts
  std::vector<EvaluatedFiring> evals;  // per child, its firing as evaluated for its f
  std::size_t next = 0;
  bool waited = false;     // the time update has been tried
  bool by_firing = false;  // entered by a firing (its step is on the path), not by waiting
  Environment::Mark mark = 0;
};

constexpr int kProbes = 2000;

// The dive's path as it goes: per step its time, rule and delay, with the actions of every step in
// one list, so that a step put on and taken off at each node allocates nothing (a PlanStep's
// vectors did, 0.7% of a workstation search); the steps become PlanSteps only as a schedule.
class Path {
 public:
  void push(Time at, RuleId rule, const EvaluatedFiring& e) {
    steps_.push_back(Step{at, rule, e.delay, actions_.size()});
    for (std::span<const Value> a : e.actions) actions_.push_back(a);
  }
  void pop() {
    actions_.truncate(steps_.back().first_action);
    steps_.pop_back();
  }
  void clear() {
    steps_.clear();
    actions_.clear();
  }
  [[nodiscard]] std::vector<PlanStep> schedule() const {
    std::vector<PlanStep> out;
    out.reserve(steps_.size());
    for (std::size_t s = 0; s < steps_.size(); ++s) {
      std::size_t end = s + 1 < steps_.size() ? steps_[s + 1].first_action : actions_.size();
      std::vector<std::vector<Value>> actions;
      for (std::size_t a = steps_[s].first_action; a < end; ++a) actions.emplace_back(actions_[a].begin(), actions_[a].end());
      out.push_back(PlanStep{steps_[s].time, steps_[s].rule, std::move(actions), steps_[s].delay});
    }
    return out;
  }

 private:
  struct Step {
    Time time;
    RuleId rule;
    Time delay;
    std::size_t first_action;  // its actions: actions_[first_action, the next step's)
  };
  std::vector<Step> steps_;
  FactList actions_;
};

}  // namespace

DiveResult dive(const CompiledRules& rs, const SearchOptions& o, Budget& budget, std::uint64_t max_nodes, double max_seconds) {
  DiveResult r;
  Environment env(rs, o.match, Trail::On, o.start);
  Estimator est(rs);
  if (!est.zero()) env.track(est);  // the zero estimate counts nothing
  std::unordered_set<std::uint64_t> seen;
  // The dive's path of environments: levels[0, depth), each kept with its storage when the
  // dive backs out of it, so entering a node allocates nothing once they have grown.
  std::vector<Level> levels;
  std::size_t depth = 0;
  Path path;

  // The enabled activations here and the f of the child each makes (from the estimator's
  // counts, without firing it: its firing evaluated into evals, which firing the child applies
  // then). With the zero estimate a child's f is the time: a firing is evaluated when it is done.
  const bool evaluate = !est.zero();
  auto children = [&](std::vector<Activation>& acts, std::vector<std::pair<Time, std::size_t>>& order,
                      std::vector<EvaluatedFiring>& evals) {
    env.activations(acts);
    order.clear();
    if (evals.size() < acts.size()) evals.resize(acts.size());
    for (std::size_t i = 0; i < acts.size(); ++i) {
      if (evaluate) env.evaluate(acts[i], evals[i]);
      order.emplace_back(env.time() + (evaluate ? est.after(env.facts(), evals[i]) : Time()), i);
    }
  };
  // Fires child i of `acts` (in the environment its firing was evaluated in) and puts its step on
  // the path.
  auto fire_onto_path = [&](const std::vector<Activation>& acts, std::vector<EvaluatedFiring>& evals, std::size_t i) {
    if (!evaluate) env.evaluate(acts[i], evals[i]);
    path.push(env.time(), acts[i].rule, evals[i]);
    env.apply(acts[i], evals[i]);
  };
  // Enters the environment now current; false when it is a dead end already seen.
  auto enter = [&](bool by_firing, Environment::Mark mark) {
    if (!seen.insert(env.hash()).second) return false;
    ++r.expanded;
    if (depth == levels.size()) levels.emplace_back();
    Level& l = levels[depth++];
    l.next = 0;
    l.waited = false;
    l.by_firing = by_firing;
    l.mark = mark;
    children(l.acts, l.order, l.evals);
    std::stable_sort(l.order.begin(), l.order.end(), [](auto& a, auto& b) { return a.first < b.first; });
    return true;
  };
  auto out_of_budget = [&] {
    return budget.spent(r.expanded) || (max_nodes && r.expanded >= max_nodes) ||
           (max_seconds > 0 && budget.seconds() >= max_seconds);
  };

  if (env.goal_holds()) {
    r.found = true;
    return r;
  }
  // First, greedy probes: from the root, the child of least f (the first probe takes the first
  // of the least; later ones break ties at random and now and then take any child), no
  // backtracking, until the goal or a dead end. Where dead ends are many and deep, a probe that
  // avoids them is found far sooner than by backtracking out of each one (three products: a
  // schedule in 681 nodes, where the backtracking dives found none in 530,000).
  std::mt19937_64 rng(0x5eed);
  std::vector<Activation> acts;
  std::vector<std::pair<Time, std::size_t>> order;
  std::vector<EvaluatedFiring> evals;
  std::vector<std::size_t> ties;
  std::unordered_set<std::uint64_t> on_probe;
  // Each probe that reaches the goal sooner than the best so far replaces it; a probe stops
  // where its f reaches the best makespan.
  for (int probe = 0; probe < kProbes; ++probe) {
    Environment::Mark root = env.mark();
    on_probe.clear();
    bool spent = false;
    for (;;) {
      if (out_of_budget()) {
        spent = true;
        break;
      }
      if (r.found && env.time() + est.current() >= r.makespan) break;
      if (env.goal_holds()) {
        r.found = true;
        r.makespan = env.time();
        r.schedule = path.schedule();
        break;
      }
      // A state seen before on this probe, the clock aside, is a loop (a part buffered and
      // retrieved for ever, each time later): a probe on it would never end, and reaching the
      // same state later is never better.
      if (!on_probe.insert(env.relative_hash()).second) break;
      ++r.expanded;
      children(acts, order, evals);
      if (acts.empty() || (o.wait && rng() % 4 == 0)) {
        if (!env.advance()) break;
        continue;
      }
      Time best = std::min_element(order.begin(), order.end())->first;
      ties.clear();
      for (auto [f, i] : order)
        if (f == best || (probe > 0 && rng() % 8 == 0)) ties.push_back(i);
      fire_onto_path(acts, evals, ties[probe == 0 ? 0 : rng() % ties.size()]);
    }
    path.clear();
    env.undo(root);
    if (spent) return r;
  }
  if (r.found) return r;
  // Depth-first alone can sink its budget into a region of dead ends (parts stranded on robots
  // with full sites) whose states are all new; a limit on f keeps it near promising paths. It
  // starts a quarter above h at the root and grows by half each round.
  Time h0 = est.current();
  Time limit = std::max(h0 + h0.div_ceil(4), Time::ticks(Time::kTicksPerUnit));
  for (;; limit = limit + limit.div_ceil(2)) {
    bool cut = false;
    seen.clear();
    if (out_of_budget()) return r;
    enter(false, env.mark());
    while (depth > 0) {
      if (out_of_budget()) return r;
      Level& l = levels[depth - 1];
      Environment::Mark m = env.mark();
      bool moved = false, by_firing = false;
      if (l.next < l.order.size()) {
        auto [f, i] = l.order[l.next++];
        if (f > limit) {
          cut = true;
          continue;
        }
        fire_onto_path(l.acts, l.evals, i);
        moved = by_firing = true;
      } else if (!l.waited && (l.acts.empty() || o.wait)) {
        l.waited = true;
        moved = env.advance();
        if (moved && env.time() + est.current() > limit) {
          cut = true;
          env.undo(m);
          continue;
        }
      } else {
        // Every child tried: back to the parent.
        if (l.by_firing) path.pop();
        env.undo(l.mark);
        --depth;
        continue;
      }
      if (!moved) continue;
      if (env.goal_holds()) {
        r.found = true;
        r.makespan = env.time();
        r.schedule = path.schedule();
        return r;
      }
      if (out_of_budget() || !enter(by_firing, m)) {
        if (by_firing) path.pop();
        env.undo(m);
      }
    }
    if (!cut || !limit.finite()) return r;  // nothing lies beyond any limit: no schedule
  }
}

}  // namespace fas::search
