// The event-driven simulation (docs/simulation.md). The world is one Environment that knows
// everything: the parts to come are on its delayed list from the start, and each firing's adds
// arrive at its sampled end. A decision sees only what the scheduler may know: the state list,
// the operations under way ending at their planned times, the parts in view (--lookahead), and,
// for the units in the cell, the parts still to come, expected at the mean rate after the known
// ones (the scheduler knows the product, not the order or the times of its parts).
#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include <fmt/format.h>

#include "engine/choice.h"
#include "engine/environment.h"
#include "detail/search.h"
#include "engine/chain_session.h"
#include "detail/simulate.h"
#include "sim/sample.h"

namespace fas {

std::size_t SimReport::finished() const {
  return static_cast<std::size_t>(std::count_if(units.begin(), units.end(), [](const UnitResult& u) { return u.finished.finite(); }));
}

Time SimReport::mean_flow() const {
  Time sum;
  std::int64_t n = 0;
  for (const UnitResult& u : units)
    if (u.finished.finite()) {
      sum += u.finished - u.first_arrival;
      ++n;
    }
  return n ? sum.div_ceil(n) : Time();
}

Time SimReport::max_flow() const {
  Time m;
  for (const UnitResult& u : units)
    if (u.finished.finite()) m = std::max(m, u.finished - u.first_arrival);
  return m;
}

namespace {

struct InProgress {
  Time planned_end, actual_end;
  std::vector<std::vector<Value>> adds;
};

class Simulator {
 public:
  Simulator(const CompiledRules& rs, const Scenario& sc, const SimulateOptions& o)
      : world_(rs), sc_(sc), o_(o), rng_(o.seed) {
    for (const Arrival& a : sc.arrivals) world_.symbols.intern(a.unit);
    arrival_ = required("Arrival");
    unit_ = required("Unit");
    open_ = required("Open");
    ready_ = required("Ready");
    sites_ = required("Sites");
    buffered_ = optional("Buffered");
    std::optional<Value> site_count = optional("SiteCount"), productive = optional("Productive");
    for (const auto& f : world_.init) {
      if (f.size() == 3 && f[0] == site_count) robots_.push_back({f[1], f[2].as_int()});
      if (f.size() == 2 && f[0] == productive) productive_.push_back(f[1]);
    }
    std::sort(robots_.begin(), robots_.end(), [&](auto& a, auto& b) { return text(a.first) < text(b.first); });
    env_.emplace(world_, MatchKind::Incremental, Trail::Off);
    // The whole stream, on the world's delayed list.
    std::set<std::string> announced;
    for (std::size_t i = 0; i < sc.arrivals.size(); ++i) {
      const Arrival& a = sc.arrivals[i];
      Value unit = Value::symbol(world_.symbols.find(a.unit));
      if (announced.insert(a.unit).second) {
        env_->schedule(a.at, std::vector<Value>{unit_, unit, Value::symbol(world_.symbols.find(a.product))});
        env_->schedule(a.at, std::vector<Value>{open_, unit});
        report_.units.push_back(UnitResult{a.unit, a.product, a.at, Time::infinity()});
        unit_index_[unit.as_symbol().index()] = report_.units.size() - 1;
      }
      env_->schedule(a.at, fields_of(i));
    }
    report_.arrivals = sc.arrivals;
    for (auto& [r, n] : robots_) report_.robots.push_back(RobotUse{text(r), {}, {}, {}, {}});
  }

  SimReport run() {
    Environment& env = *env_;
    // Facts due at time 0 come in first.
    if (env.next_event() == env.time()) advance();
    for (;;) {
      if (o_.interrupt && o_.interrupt->load(std::memory_order_relaxed)) return finish("interrupted");
      Time now = env.time();
      while (next_arrival_ < sc_.arrivals.size() && sc_.arrivals[next_arrival_].at <= now) ++next_arrival_;
      if (next_arrival_ == sc_.arrivals.size() && env.goal_holds()) {
        report_.completed = true;
        return finish("");
      }
      if (report_.firings.size() >= o_.max_firings) return finish("max-firings");
      handles_.clear();
      env.agenda().for_each_ordered([&](Agenda::Handle h) { handles_.push_back(h); });
      if (!handles_.empty()) {
        std::optional<std::size_t> pick = decide(now);
        if (pick) {
          fire(handles_[*pick]);
          continue;
        }
      }
      Time next = env.next_event();
      // Without a goal nothing ends the run but --until: a quiescent cell waits for it.
      if (!next.finite() && !world_.goal && o_.until.finite()) next = o_.until + Time::ticks(1);
      if (!next.finite()) return finish("dead-end");
      if (next > o_.until) {
        account(now, o_.until);
        return finish("until", o_.until);
      }
      account(now, next);
      advance();
    }
  }

 private:
  Value required(const char* name) const {
    if (std::optional<Value> v = optional(name)) return *v;
    throw ScenarioError(0, 0, fmt::format("the rule set has no '{}' facts: import the stdlib's conveyor, robot and buffer "
                                          "(docs/simulation.md)", name));
  }
  std::optional<Value> optional(const char* name) const {
    SymbolId id = world_.symbols.find(name);
    return id.valid() ? std::optional(Value::symbol(id)) : std::nullopt;
  }

  // Definition 4's time update in the world, its unconditional firings recorded.
  void advance() {
    ticked_.clear();
    env_->advance(&ticked_);
    for (PeriodicFiring& p : ticked_) {
      SimFiring f;
      f.start = env_->time();
      f.duration = f.planned = p.delay;
      f.rule = p.activation.rule;
      if (!p.actions.empty()) f.action = action_text(p.actions[0]);
      f.actions = p.actions;
      report_.firings.push_back(std::move(f));
    }
  }

  std::string text(const Value& v) const { return v.to_string(world_.symbols); }
  std::string action_text(std::span<const Value> a) const {
    std::string s = "(";
    for (std::size_t i = 0; i < a.size(); ++i) s += (i ? " " : "") + text(a[i]);
    return s + ")";
  }

  std::vector<Value> fields_of(std::size_t i) const {
    const Arrival& a = sc_.arrivals[i];
    return {arrival_, Value::integer(static_cast<std::int64_t>(i + 1)), Value::symbol(world_.symbols.find(a.unit)),
            Value::symbol(world_.symbols.find(a.part))};
  }

  // The activation to fire now (an index into handles_), or nothing: wait for the next event.
  std::optional<std::size_t> decide(Time now) {
    ++report_.decisions;
    if (o_.policy == Policy::Priority || handles_.size() == 1) return 0;
    EnvironmentState st = known(now);
    SearchOptions so;
    so.start = &st;
    so.max_nodes = o_.decision_nodes;
    so.time_limit = o_.decision_ms / 1000;
    so.tt_mb = o_.tt_mb;
    so.sort = o_.sort;
    so.commute = o_.commute;
    so.interrupt = o_.interrupt;
    auto t0 = std::chrono::steady_clock::now();
    SearchResult r = plan_schedule(world_, so);
    report_.latency_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ++report_.searched;
    if (r.proven()) ++report_.proven;
    report_.nodes += r.stats.expanded + r.stats.dive_expanded;
    std::optional<std::size_t> pick = first_step_choice(*env_, handles_, r, env_->next_event().finite(), scratch_);
    if (!pick) ++report_.waits;
    return pick;
  }

  // What the scheduler knows at `now`, as an environment to search from.
  EnvironmentState known(Time now) {
    EnvironmentState st;
    st.time = now;
    const WorkingMemory& wm = env_->facts();
    for (FactId f : wm.by_tag()) st.facts.emplace_back(wm.fields(f).begin(), wm.fields(f).end());
    for (const InProgress& p : running_)
      if (p.actual_end > now)
        for (const auto& a : p.adds) st.delayed.push_back({std::max(now, p.planned_end), a});
    std::size_t seen = next_arrival_;
    std::size_t view = o_.policy == Policy::Offline ? sc_.arrivals.size() : std::min(sc_.arrivals.size(), next_arrival_ + o_.lookahead);
    std::set<std::string> units_known;
    std::set<std::pair<std::string, std::string>> parts_known;
    for (std::size_t i = 0; i < view; ++i) {
      const Arrival& a = sc_.arrivals[i];
      parts_known.emplace(a.unit, a.part);
      bool first = units_known.insert(a.unit).second;
      if (i < seen) continue;
      Value unit = Value::symbol(world_.symbols.find(a.unit));
      if (first) {  // none of it here yet: it comes with its first part
        st.delayed.push_back({a.at, {unit_, unit, Value::symbol(world_.symbols.find(a.product))}});
        st.delayed.push_back({a.at, {open_, unit}});
      }
      st.delayed.push_back({a.at, fields_of(i)});
    }
    if (o_.policy == Policy::Offline) return ordered(std::move(st));
    // The parts still to come of the units known, after the known ones, at the mean rate.
    Time last = view > 0 ? sc_.arrivals[view - 1].at : now;
    Time gap = sc_.random ? sc_.mean_interarrival
               : seen > 1 ? (sc_.arrivals[seen - 1].at - sc_.arrivals[0].at).div_ceil(static_cast<std::int64_t>(seen - 1))
                          : Time();
    std::int64_t n = static_cast<std::int64_t>(view);
    Time at = std::max(last, now);
    for (const UnitResult& u : report_.units) {
      if (!units_known.count(u.unit)) continue;
      for (const andor::Graph& g : world_.graphs) {
        if (g.name != u.product) continue;
        for (const andor::Node& node : g.nodes) {
          if (!node.is_part || parts_known.count({u.unit, node.name})) continue;
          at += gap;
          st.delayed.push_back({at, {arrival_, Value::integer(++n), Value::symbol(world_.symbols.find(u.unit)),
                                     Value::symbol(world_.symbols.find(node.name))}});
        }
      }
    }
    return ordered(std::move(st));
  }

  // The delayed facts by time (the order they come in at one time kept), and the ticks.
  EnvironmentState ordered(EnvironmentState st) const {
    order_delayed(st);
    st.ticks = env_->ticks();
    return st;
  }

  void fire(Agenda::Handle h) {
    Environment& env = *env_;
    Activation a = env.agenda().get(h);
    const Rule& rule = world_.rule(a.rule);
    env.evaluate(a, scratch_);
    SimFiring f;
    f.start = env.time();
    f.rule = a.rule;
    f.planned = scratch_.delay;
    f.duration = sampled(rule, scratch_.delay);
    scratch_.delay = f.duration;
    if (!scratch_.actions.empty()) {
      f.action = action_text(scratch_.actions[0]);
      f.actions = scratch_.actions.vectors();
      f.productive = std::find(productive_.begin(), productive_.end(), scratch_.actions[0][0]) != productive_.end();
    }
    for (FactId d : scratch_.deletes) {
      auto fields = env.facts().fields(d);
      if (fields.size() == 2 && fields[0] == ready_) f.robots.push_back(text(fields[1]));
      if (fields.size() == 2 && fields[0] == open_)
        if (auto it = unit_index_.find(fields[1].as_symbol().index()); it != unit_index_.end())
          report_.units[it->second].finished = env.time();
    }
    if (f.duration > Time() && !scratch_.adds.empty())
      running_.push_back(InProgress{f.start + f.planned, arrival_time(rule, f.start, f.duration), scratch_.adds.vectors()});
    env.retire(h);
    env.apply(a, scratch_);
    std::erase_if(running_, [&](const InProgress& p) { return p.actual_end <= env.time(); });
    report_.firings.push_back(std::move(f));
    if (o_.on_progress && report_.firings.size() % 1000 == 0) o_.on_progress(env.time(), report_.finished(), report_.decisions);
  }

  Time sampled(const Rule& rule, Time planned) {
    if (!rule.delay.stochastic()) return planned;
    double point = rule.delay.plan_value();
    double draw = rng_.draw(rule.delay.fixed);
    double units = rule.delay.kind == Delay::Kind::Fixed ? draw : (point > 0 ? planned.units() / point * draw : 0.0);
    std::optional<Time> t = Time::from_units(units);
    if (!t || *t < Time()) throw RunError(rule.name, fmt::format("rule {}: a sampled duration of {} is not a time", rule.name, units));
    return *t;
  }

  // The robots' states and the buffer over [from, to): as they are after the firings at `from`.
  void account(Time from, Time to) {
    if (to <= from) return;
    Time span = to - from;
    const WorkingMemory& wm = env_->facts();
    std::int64_t buffered = 0;
    std::map<std::uint32_t, std::int64_t> free;
    std::set<std::uint32_t> ready;
    for (std::size_t id = 0; id < wm.id_bound(); ++id) {
      if (!wm.alive(FactId::from_index(id))) continue;
      auto f = wm.fields(FactId::from_index(id));
      if (buffered_ && f[0] == *buffered_) ++buffered;
      else if (f.size() == 2 && f[0] == ready_) ready.insert(f[1].as_symbol().index());
      else if (f.size() == 3 && f[0] == sites_ && f[2].kind() == ValueKind::Int) free[f[1].as_symbol().index()] = f[2].as_int();
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      std::uint32_t r = robots_[i].first.as_symbol().index();
      RobotUse& u = report_.robots[i];
      if (!ready.count(r)) u.busy += span;
      else if (free.count(r) && free[r] < robots_[i].second) u.blocked += span;
      else u.idle += span;
    }
    if (report_.buffer.empty() || report_.buffer.back().second != buffered) report_.buffer.emplace_back(from, buffered);
    report_.buffer_max = std::max(report_.buffer_max, buffered);
    buffer_area_ += static_cast<double>(buffered) * span.units();
  }

  SimReport finish(const char* stopped) { return finish(stopped, env_->time()); }
  SimReport finish(const char* stopped, Time end) {
    report_.stopped = stopped;
    report_.symbols = world_.symbols;
    report_.end = end;
    report_.buffer_mean = report_.end > Time() ? buffer_area_ / report_.end.units() : 0;
    report_.policy = o_.policy == Policy::Search ? "search" : o_.policy == Policy::Priority ? "priority" : "offline";
    for (RobotUse& u : report_.robots) {
      Time busy;  // productive time within what was simulated
      for (const SimFiring& f : report_.firings)
        if (f.productive && std::find(f.robots.begin(), f.robots.end(), u.robot) != f.robots.end())
          busy += std::min(f.start + f.duration, report_.end) - std::min(f.start, report_.end);
      u.productive = busy;
    }
    return std::move(report_);
  }

  CompiledRules world_;
  const Scenario& sc_;
  SimulateOptions o_;
  sim::Sampler rng_;
  Value arrival_ = Value::integer(0), unit_ = arrival_, open_ = arrival_, ready_ = arrival_, sites_ = arrival_;
  std::optional<Value> buffered_;
  std::vector<std::pair<Value, std::int64_t>> robots_;  // robot, sites
  std::vector<Value> productive_;  // the first words of productive actions
  std::map<std::uint32_t, std::size_t> unit_index_;  // unit symbol: its UnitResult
  std::optional<Environment> env_;
  std::vector<Agenda::Handle> handles_;
  std::vector<InProgress> running_;
  std::vector<PeriodicFiring> ticked_;
  EvaluatedFiring scratch_;
  std::size_t next_arrival_ = 0;
  double buffer_area_ = 0;
  SimReport report_;
};

}  // namespace

SimReport simulate(const CompiledRules& rs, const Scenario& scenario, const SimulateOptions& options) {
  return Simulator(rs, scenario, options).run();
}

}  // namespace fas
