#include "fas/session.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "engine/firing.h"
#include "match/rete_matcher.h"

namespace fas {

namespace {

struct Delayed {
  Time time;
  std::uint64_t seq;  // entries due at one time arrive in the order they were made
  std::vector<Value> fields;
  bool operator>(const Delayed& o) const { return time != o.time ? time > o.time : seq > o.seq; }
};

struct Tick {
  Time time;
  RuleId rule;
  bool operator>(const Tick& o) const { return time != o.time ? time > o.time : o.rule < rule; }
};

}  // namespace

struct Session::Impl {
  std::shared_ptr<const RuleSet> rs;
  WorkingMemory wm;
  Agenda agenda;
  ReteMatcher matcher;
  Time now;
  std::priority_queue<Delayed, std::vector<Delayed>, std::greater<>> delayed;
  std::priority_queue<Tick, std::vector<Tick>, std::greater<>> ticks;
  std::uint64_t seq = 0;
  std::vector<Activation> due;  // unconditional matches to fire at the current tick, in order

  explicit Impl(std::shared_ptr<const RuleSet> r) : rs(std::move(r)), matcher(*rs, wm, agenda) {}

  WorkingMemory::Insert insert(std::span<const Value> fields) {
    auto r = wm.insert(fields);
    if (r.inserted) matcher.on_insert(r.id);
    return r;
  }

  bool erase(FactId f) {
    if (!wm.alive(f)) return false;
    matcher.on_erase(f);
    wm.erase(f);
    return true;
  }

  Firing fire(Agenda::Handle h) {
    const Activation& a = agenda.get(h);
    const Rule& rule = rs->rule(a.rule);
    Firing f;
    f.time = now;
    f.rule = a.rule;
    f.facts.assign(a.facts.begin(), a.facts.end());
    for (FactId id : f.facts)
      f.matched.push_back(id.valid() ? std::vector<Value>(wm.fields(id).begin(), wm.fields(id).end())
                                     : std::vector<Value>{});
    EvaluatedFiring e;
    evaluate_firing(*rs, wm, a, e);  // from the match, before the match changes
    f.actions = std::move(e.actions);
    f.delay = e.delay;
    if (!rule.unconditional) agenda.retire(h);  // refraction; an unconditional rule fires every period
    for (FactId d : e.deletes) erase(d);
    for (auto& fields : e.adds) {
      if (f.delay == Time()) insert(fields);
      else delayed.push(Delayed{arrival_time(rule, now, f.delay), seq++, std::move(fields)});
    }
    return f;
  }

  // Seed 000, Definition 4, step 2: the next instant at which something happens.
  bool advance() {
    bool any_periodic = false;
    for (std::size_t r = 0; r < rs->rules.size() && !any_periodic; ++r)
      if (rs->rules[r].unconditional && !agenda.periodic(RuleId::from_index(r)).empty()) any_periodic = true;
    if (delayed.empty() && !any_periodic) return false;
    Time next = delayed.empty() ? Time::infinity() : delayed.top().time;
    if (any_periodic && !ticks.empty()) next = std::min(next, ticks.top().time);
    if (!next.finite()) return false;
    now = next;
    while (!delayed.empty() && delayed.top().time <= now) {
      Delayed d = delayed.top();
      delayed.pop();
      insert(d.fields);
    }
    while (!ticks.empty() && ticks.top().time <= now) {
      Tick t = ticks.top();
      ticks.pop();
      const Rule& rule = rs->rule(t.rule);
      Time period = plan_period(rule);
      // Ticks passed while nothing could fire keep their phase: T, 2T, 3T, ...
      Time at = first_tick_from(t.time, period, now);
      if (at == now) {
        for (Agenda::Handle h : agenda.periodic(t.rule)) due.push_back(agenda.get(h));
        at += period;
      }
      ticks.push(Tick{at, t.rule});
    }
    return true;
  }
};

Session::Session(std::shared_ptr<const RuleSet> rules) : impl_(std::make_unique<Impl>(std::move(rules))) {
  for (const auto& fact : impl_->rs->init) impl_->insert(fact);
  for (std::size_t r = 0; r < impl_->rs->rules.size(); ++r) {
    const Rule& rule = impl_->rs->rules[r];
    if (rule.unconditional)
      impl_->ticks.push(Tick{plan_period(rule), RuleId::from_index(r)});
  }
}

Session::~Session() = default;

const RuleSet& Session::rules() const { return *impl_->rs; }
const WorkingMemory& Session::facts() const { return impl_->wm; }
const Agenda& Session::agenda() const { return impl_->agenda; }
Time Session::time() const { return impl_->now; }
bool Session::goal_holds() const { return impl_->matcher.goal_matches() > 0; }
std::size_t Session::pending() const { return impl_->delayed.size(); }

WorkingMemory::Insert Session::assert_fact(std::span<const Value> fields) { return impl_->insert(fields); }
bool Session::retract_fact(FactId id) { return impl_->erase(id); }

std::optional<Firing> Session::step() {
  Impl& s = *impl_;
  for (;;) {
    // Unconditional firings due now go first, each if its match still holds.
    while (!s.due.empty()) {
      Activation a = std::move(s.due.front());
      s.due.erase(s.due.begin());
      for (Agenda::Handle h : s.agenda.periodic(a.rule))
        if (std::equal(a.facts.begin(), a.facts.end(), s.agenda.get(h).facts.begin(), s.agenda.get(h).facts.end()) &&
            std::equal(a.tags.begin(), a.tags.end(), s.agenda.get(h).tags.begin(), s.agenda.get(h).tags.end()))
          return s.fire(h);  // the same match (ids are reused, time tags are not)
    }
    if (auto best = s.agenda.best()) return s.fire(*best);
    if (!s.advance()) return std::nullopt;
  }
}

}  // namespace fas
