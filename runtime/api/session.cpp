#include "fas/session.h"

#include <algorithm>

#include <fmt/format.h>

#include "api/convert.h"
#include "detail/run_error.h"
#include "detail/search.h"
#include "engine/choice.h"
#include "engine/environment.h"

namespace fas {

namespace {

struct Op {
  OperationId id;
  RuleId rule;
  Time started, planned_end;
  std::vector<std::vector<Value>> adds;
};

bool slot_takes(const StateSlot& s, const Value& v) {
  if (s.is_const) return s.constant == v;
  switch (s.type) {
    case SlotType::Any: return true;
    case SlotType::Sym: return v.kind() == ValueKind::Symbol;
    case SlotType::Int: return v.kind() == ValueKind::Int;
    case SlotType::Num: return v.is_number();
    case SlotType::Str: return v.kind() == ValueKind::String;
  }
  return false;
}

}  // namespace

// The environment core with its trail off (as chain runs and the simulator), over a private copy
// of the rule set's tables: a host's new symbols (unit names) are interned there, never in the
// shared tables. An operation's adds are held here, not on the delayed list, so that a host can
// end it early or late.
struct Session::Impl {
  RuleSet rules;
  CompiledRules world;
  SessionOptions options;
  Environment env;
  std::vector<Op> ops;  // in the order started
  OperationId next_op = 1;
  std::function<void(const Firing&)> callback;
  EvaluatedFiring scratch;
  std::vector<PeriodicFiring> ticked;
  std::vector<Agenda::Handle> handles;
  SessionStats stats;

  Impl(RuleSet r, SessionOptions o)
      : rules(std::move(r)), world(rules.tables()), options(o), env(world, MatchKind::Incremental, Trail::Off) {}

  [[nodiscard]] bool timed() const { return options.completion == Completion::Timed; }

  // The fact's values, interned once its shape is known to be declared (a refused fact leaves
  // no symbol behind).
  std::vector<Value> checked_fact(const Fact& fact) {
    std::vector<Value> v = api::peek_values(fact, world.symbols);
    if (v.empty()) throw Error(ErrorKind::Input, "a fact needs at least its name: (Name field...)");
    if (v[0].kind() != ValueKind::Symbol)
      throw Error(ErrorKind::Input, fmt::format("{}: a fact's first field names its state, a symbol", to_string(fact)));
    if (world.states.empty()) return api::to_values(fact, world.symbols);  // nothing declared: any shape
    bool named = false;
    for (const State& s : world.states) {
      if (s.slots.empty() || !s.slots[0].is_const || !(s.slots[0].constant == v[0])) continue;
      named = true;
      if (s.slots.size() != v.size()) continue;
      bool ok = true;
      for (std::size_t i = 1; i < v.size() && ok; ++i) ok = slot_takes(s.slots[i], v[i]);
      if (ok) return api::to_values(fact, world.symbols);
    }
    if (!named)
      throw Error(ErrorKind::Input, fmt::format("{}: the rule set declares no state {}", to_string(fact), fact[0].text()));
    throw Error(ErrorKind::Input, fmt::format("{}: no declared state {} has {} fields of these types", to_string(fact),
                                              fact[0].text(), v.size()));
  }

  void emit(const Firing& f) {
    ++stats.firings;
    if (callback) callback(f);
  }

  Firing fire(Agenda::Handle h) {
    Activation a = env.agenda().get(h);  // the agenda's entry goes with its match
    const Rule& rule = world.rule(a.rule);
    env.evaluate(a, scratch);  // throws RunError, changing nothing
    Firing f;
    f.rule = rule.name;
    f.time = env.time();
    f.duration = scratch.delay;
    f.actions = api::to_facts(scratch.actions.vectors(), world.symbols);
    if (scratch.delay > Time() && !scratch.adds.empty()) {
      Time end = arrival_time(rule, env.time(), scratch.delay);
      f.operation = next_op++;
      ops.push_back(Op{f.operation, a.rule, env.time(), end, scratch.adds.vectors()});
      scratch.adds.clear();
    }
    env.retire(h);
    env.apply(a, scratch);
    emit(f);
    return f;
  }

  void end(std::vector<Op>::iterator it) {
    Op op = std::move(*it);
    ops.erase(it);
    for (const auto& add : op.adds) env.assert_fact(add);
  }

  // The next time something comes in without the host: a delayed fact, an unconditional
  // firing, and (Timed) an operation's planned end.
  [[nodiscard]] Time next_timed() const {
    Time t = env.next_event();
    if (timed())
      for (const Op& op : ops) t = std::min(t, op.planned_end);
    return t;
  }

  void advance(Time to) {
    for (;;) {
      Time due = env.next_event();
      Time t = next_timed();  // due, or an operation's end before it
      if (t > to) break;
      if (due == t) {
        ticked.clear();
        env.advance(&ticked);
        for (PeriodicFiring& p : ticked) {
          Firing f;
          f.rule = world.rule(p.activation.rule).name;
          f.time = env.time();
          f.duration = p.delay;
          f.actions = api::to_facts(p.actions, world.symbols);
          emit(f);
        }
      } else {
        env.set_time(t);
      }
      if (timed())
        while (true) {
          auto it = std::find_if(ops.begin(), ops.end(), [&](const Op& op) { return op.planned_end <= t; });
          if (it == ops.end()) break;
          end(it);
        }
    }
    env.set_time(to);
  }

  // What the session knows, as an environment to search from: its state and delayed lists, and
  // the operations under way ending at their planned ends (now, for those overdue).
  [[nodiscard]] EnvironmentState known() const {
    EnvironmentState st = env.snapshot();
    std::vector<EnvironmentState::Pending> delayed;
    for (const Op& op : ops)
      for (const auto& add : op.adds) delayed.push_back({std::max(env.time(), op.planned_end), add});
    delayed.insert(delayed.end(), st.delayed.begin(), st.delayed.end());
    st.delayed = std::move(delayed);
    order_delayed(st);
    return st;
  }

  [[nodiscard]] Schedule schedule_of(const SearchResult& r) const {
    Schedule s;
    s.found = r.found;
    s.proof = r.proof;
    s.stopped_by = r.stopped_by;
    s.makespan = r.makespan;
    s.lower_bound = r.lower_bound;
    s.nodes = r.stats.expanded + r.stats.dive_expanded;
    for (const PlanStep& p : r.schedule)
      s.steps.push_back(ScheduleStep{p.time, world.rule(p.rule).name, api::to_facts(p.actions, world.symbols), p.duration});
    return s;
  }
};

Session::Session(RuleSet rules, SessionOptions options) : impl_(std::make_unique<Impl>(std::move(rules), options)) {}
Session::~Session() = default;
Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

void Session::on_firing(std::function<void(const Firing&)> callback) { impl_->callback = std::move(callback); }

bool Session::assert_fact(const Fact& fact) {
  std::vector<Value> v = impl_->checked_fact(fact);
  return impl_->env.assert_fact(v).inserted;
}

void Session::assert_fact_at(const Fact& fact, Time at) {
  if (at < impl_->env.time() || !at.finite())
    throw Error(ErrorKind::Input, fmt::format("{} at {}: the clock is at {}", to_string(fact), at.text(), impl_->env.time().text()));
  std::vector<Value> v = impl_->checked_fact(fact);
  if (at == impl_->env.time()) impl_->env.assert_fact(v);
  else impl_->env.schedule(at, v);
}

void Session::retract_fact(const Fact& fact) {
  std::vector<Value> v = api::peek_values(fact, impl_->world.symbols);  // a fact with an unknown symbol is not there
  FactId id = v.empty() ? FactId() : impl_->env.facts().find(v);
  if (!id.valid()) throw Error(ErrorKind::Input, fmt::format("{}: no such fact in the state list", to_string(fact)));
  impl_->env.retract_fact(id);
}

void Session::advance(Time to) {
  if (to < impl_->env.time() || !to.finite())
    throw Error(ErrorKind::Input, fmt::format("advance to {}: the clock is at {}", to.text(), impl_->env.time().text()));
  impl_->advance(to);
}

void Session::finished(OperationId op) {
  auto it = std::find_if(impl_->ops.begin(), impl_->ops.end(), [&](const Op& o) { return o.id == op; });
  if (it == impl_->ops.end()) throw Error(ErrorKind::Input, fmt::format("operation {} is not under way", op));
  impl_->end(it);
}

std::optional<Firing> Session::step() {
  Impl& s = *impl_;
  for (;;) {
    if (auto best = s.env.agenda().best()) return s.fire(*best);
    Time t = s.next_timed();
    if (!t.finite()) return std::nullopt;
    s.advance(t);
  }
}

Decision Session::decide(const Budget& budget) {
  Impl& s = *impl_;
  Decision d;
  ++s.stats.decisions;
  s.handles.clear();
  s.env.agenda().for_each_ordered([&](Agenda::Handle h) { s.handles.push_back(h); });
  if (s.handles.empty()) {
    d.next_event = next_event();
    return d;
  }
  std::size_t pick = 0;
  if (s.handles.size() > 1) {
    EnvironmentState st = s.known();
    SearchOptions so;
    so.start = &st;
    so.max_nodes = budget.nodes;
    so.time_limit = budget.milliseconds / 1000;
    so.tt_mb = std::min(budget.tt_mb, kMaxTranspositionMb);
    so.sort = false;  // as the simulator: the agenda's order among equal estimates
    SearchResult r = plan_schedule(s.world, so);
    d.searched = true;
    ++s.stats.searched;
    if (r.proven()) ++s.stats.proven;
    d.schedule = s.schedule_of(r);
    s.stats.nodes += d.schedule.nodes;
    std::optional<std::size_t> choice = first_step_choice(s.env, s.handles, r, next_event().finite(), s.scratch);
    if (!choice) {  // waiting is better
      d.next_event = next_event();
      return d;
    }
    pick = *choice;
  }
  d.fired = s.fire(s.handles[pick]);
  d.next_event = next_event();
  return d;
}

Schedule Session::plan(const PlanOptions& options) const {
  EnvironmentState st = impl_->known();
  SearchOptions so;
  so.start = &st;
  so.max_nodes = options.max_nodes;
  so.time_limit = options.time_limit;
  so.tt_mb = std::min(options.tt_mb, kMaxTranspositionMb);
  so.wait = options.wait;
  so.threads = std::max(1u, options.threads);
  return impl_->schedule_of(plan_schedule(impl_->world, so));
}

const RuleSet& Session::rules() const { return impl_->rules; }
Time Session::time() const { return impl_->env.time(); }
bool Session::goal_holds() const { return impl_->env.goal_holds(); }

std::vector<Fact> Session::facts() const {
  const WorkingMemory& wm = impl_->env.facts();
  std::vector<Fact> out;
  for (FactId f : wm.by_tag()) out.push_back(api::to_fact(wm.fields(f), impl_->world.symbols));
  return out;
}

std::vector<Operation> Session::operations() const {
  std::vector<Operation> out;
  for (const Op& op : impl_->ops)
    out.push_back(Operation{op.id, impl_->world.rule(op.rule).name, op.started, op.planned_end,
                            api::to_facts(op.adds, impl_->world.symbols)});
  return out;
}

Time Session::next_event() const {
  Time t = impl_->env.next_event();
  for (const Op& op : impl_->ops) t = std::min(t, std::max(impl_->env.time(), op.planned_end));
  return t;
}

SessionStats Session::stats() const { return impl_->stats; }

}  // namespace fas
