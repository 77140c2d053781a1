#include "engine/replay.h"

#include "engine/environment.h"
#include "engine/firing.h"

namespace fas {

namespace {

void keep_facts(const Environment& env, ReplayResult& r) {
  const WorkingMemory& wm = env.facts();
  for (FactId id : wm.by_tag()) {
    auto f = wm.fields(id);
    r.facts.emplace_back(f.begin(), f.end());
  }
  env.for_each_pending([&](Time t, std::span<const Value> f) { r.pending.emplace_back(t, std::vector<Value>(f.begin(), f.end())); });
}

// Time moves on to `t`: every delayed fact and unconditional firing due by then comes in.
void move_to(Environment& env, Time t) {
  while (env.next_event() <= t)
    if (!env.advance()) break;
  if (env.time() < t) env.set_time(t);
}

}  // namespace

ReplayResult replay_schedule(const CompiledRules& rs, std::span<const ReplayStep> steps, bool settle) {
  ReplayResult r;
  Environment env(rs, MatchKind::Incremental, Trail::Off);
  std::vector<Activation> acts;
  EvaluatedFiring scratch;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ReplayStep& s = steps[i];
    r.failed = i;
    if (s.time < env.time()) {
      r.failure = ReplayResult::Failure::TimeGoesBack;
      r.makespan = env.time();
      keep_facts(env, r);
      return r;
    }
    move_to(env, s.time);
    env.activations(acts);
    const Activation* chosen = nullptr;
    bool any = false;
    r.offered.clear();
    for (const Activation& a : acts) {
      if (a.rule != s.rule) continue;
      any = true;
      if (!s.actions) {
        chosen = &a;
        break;
      }
      env.evaluate(a, scratch);
      if (scratch.actions == *s.actions) {
        chosen = &a;
        break;
      }
      r.offered.push_back(scratch.actions.vectors());
    }
    if (!chosen) {
      r.failure = any ? ReplayResult::Failure::NoSuchAction : ReplayResult::Failure::NotEnabled;
      r.makespan = env.time();
      keep_facts(env, r);
      return r;
    }
    env.fire(*chosen, scratch);
    r.fired.push_back({env.time(), scratch.actions.vectors(), scratch.delay});
  }
  r.offered.clear();
  // The last steps' facts arrive; the goal holds then, or never.
  while (settle && !env.goal_holds())
    if (!env.advance()) break;
  r.makespan = env.time();
  if (!env.goal_holds()) r.failure = ReplayResult::Failure::GoalUnmet;
  keep_facts(env, r);
  return r;
}

}  // namespace fas
