#include "engine/environment.h"

#include "detail/hash.h"
#include "match/rete_matcher.h"
#include "native/native_matcher.h"

#include <algorithm>
#include <array>
#include <bit>
#include <iterator>
#include <stdexcept>

#include <boost/container/small_vector.hpp>

namespace fas {

namespace {
std::uint64_t time_bits(Time t) { return static_cast<std::uint64_t>(t.ticks()); }
}  // namespace

// The environment's hash is a sum of avalanched terms, so equal multisets hash alike in any
// order; a weaker mix lets differences confined to the top bit cancel in the sum.
void Environment::HashSums::fact(FactHash h, int sign) {
  auto s = static_cast<std::uint64_t>(static_cast<std::int64_t>(sign));
  facts += s * h.main;
  facts_check += s * h.alt;
}

// A term is one avalanche of the fact's hash (already avalanched) and its due time, multiplied
// apart; the state's hash one avalanche of the sums and the time (hash_combine's two avalanches a
// step made the hash and its terms 2% of a native search node).
Environment::DelayedTerms Environment::HashSums::delayed_terms(Time due, FactHash h) {
  return {avalanche(h.main ^ (time_bits(due) * 0xD6E8FEB86659FD93ull + 0x9E3779B97F4A7C15ull)),
          avalanche(h.alt ^ std::rotl(time_bits(due), 31))};
}

void Environment::HashSums::add_delayed(const DelayedTerms& t, int sign) {
  auto s = static_cast<std::uint64_t>(static_cast<std::int64_t>(sign));
  delayed += s * t.main;
  delayed_check += s * t.check;
}

std::uint64_t Environment::HashSums::hash(Time now) const {
  return avalanche(facts + std::rotl(delayed, 29) * 0x9FB21C651E98DF25ull + time_bits(now) * 0xC2B2AE3D27D4EB4Full);
}

std::uint64_t Environment::HashSums::check(Time now) const {
  return avalanche((facts_check * 0x9FB21C651E98DF25ull) ^ std::rotl(delayed_check, 23) ^
                   (time_bits(now) * 0xBF58476D1CE4E5B9ull + 0x13198A2E03707344ull));
}

Environment::Environment(const CompiledRules& rs, MatchKind kind, Trail trail, const EnvironmentState* start, FactList* init)
    : rs_(rs), kind_(kind), trail_on_(trail == Trail::On), agenda_(wm_, trail_on_ ? Agenda::Kind::Flat : Agenda::Kind::Ordered),
      ticks_(rs.rules.size(), Time::infinity()), shapes_(firing_shapes(rs)) {
  if (kind == MatchKind::Naive) naive_ = std::make_unique<NaiveMatcher>(rs);
  else if (rs.native) delta_ = std::make_unique<NativeMatcher>(rs, wm_, agenda_, kind == MatchKind::Recompute);
  else delta_ = std::make_unique<ReteMatcher>(rs, wm_, agenda_);
  for (std::size_t r = 0; r < rs.rules.size(); ++r)
    if (rs.rules[r].unconditional) {
      ticks_[r] = plan_period(rs.rules[r]);
      periodic_rules_ = true;
    }
  if (!start) {
    if (init) adopt_initial(*init);
    else insert_initial(rs.init);
  } else {
    now_ = start->time;
    insert_initial(start->facts);
    for (const auto& p : start->delayed) delayed_in(Key{std::max(p.at, now_), seq_++}, p.fields);
    for (std::size_t r = 0; r < start->ticks.size() && r < ticks_.size(); ++r)
      if (rs.rules[r].unconditional) ticks_[r] = start->ticks[r];
  }
  // What is undone is what came after the start.
  if (trail_on_ && delta_) delta_->keep_log();
}

EnvironmentState Environment::snapshot() const {
  EnvironmentState s;
  s.time = now_;
  for (FactId f : wm_.by_tag()) s.facts.emplace_back(wm_.fields(f).begin(), wm_.fields(f).end());
  for (const auto& [key, p] : delayed_) {
    auto fields = wm_.stored(p.offset, p.arity);
    s.delayed.push_back({key.first, std::vector<Value>(fields.begin(), fields.end())});
  }
  s.ticks = ticks_;
  return s;
}

Time Environment::next_event() const {
  Time next = delayed_.empty() ? Time::infinity() : delayed_.begin()->first.first;
  // An unconditional rule's tick counts only while it has a match to fire (as in advance()).
  if (delta_ && !delta_->recomputes()) {
    agenda_.for_each_periodic([&](Agenda::Handle h) { next = std::min(next, ticks_[agenda_.get(h).rule.index()]); });
    return next;
  }
  std::vector<Activation> periodic;
  periodic_activations(periodic);
  for (const Activation& a : periodic) next = std::min(next, ticks_[a.rule.index()]);
  return next;
}

WorkingMemory::Insert Environment::assert_fact(std::span<const Value> fields) { return insert(fields, 0, true); }

bool Environment::retract_fact(FactId id) {
  if (!wm_.alive(id)) return false;
  erase(id, true);
  return true;
}

void Environment::schedule(Time at, std::span<const Value> fields) {
  auto key = std::pair(std::max(at, now_), seq_++);
  delayed_in(key, fields);
  record(DelayedIn{key});
}

void Environment::set_time(Time t) {
  if (t <= now_) return;
  record(TimeWas{now_});
  now_ = t;
}

void Environment::retire(Agenda::Handle h) { agenda_.retire(h); }

bool Environment::goal_holds() const {
  return delta_ ? delta_->goal_matches() > 0 : naive_->goal_matches(wm_) > 0;
}

void Environment::activations(std::vector<Activation>& out) const {
  out.clear();
  if (naive_) {
    out = naive_->activations(wm_);
    return;
  }
  if (delta_->recomputes()) return delta_->activations(false, out);
  agenda_.for_each_ordered([&](Agenda::Handle h) { out.push_back(agenda_.get(h)); });
}

std::uint64_t Environment::hash() const { return sums_.hash(now_); }

std::uint64_t Environment::relative_hash() const {
  std::uint64_t h = sums_.facts;
  for (const auto& [key, p] : delayed_) h += hash_combine(p.hash.main, time_bits(key.first - now_));
  for (std::size_t r = 0; r < ticks_.size(); ++r)
    if (ticks_[r].finite()) h = hash_combine(h, hash_combine(r, time_bits(ticks_[r] - now_)));
  return h;
}

std::uint64_t Environment::check() const { return sums_.check(now_); }

template <class Fields, class Insert>
void Environment::insert_ahead(std::size_t n, Fields fields_of, Insert insert_one) {
  // A million facts probe a 32 MiB index at random: each probe's miss is started kAhead facts
  // before the insert that needs it.
  constexpr std::size_t kAhead = 8;
  std::array<FactHash, kAhead> ahead;
  auto fetch = [&](std::size_t i) {
    ahead[i % kAhead] = fact_hash(fields_of(i));
    wm_.prefetch(ahead[i % kAhead].main);
  };
  for (std::size_t i = 0; i < std::min(kAhead, n); ++i) fetch(i);
  for (std::size_t i = 0; i < n; ++i) {
    FactHash h = ahead[i % kAhead];
    if (i + kAhead < n) fetch(i + kAhead);
    insert_one(i, h);
  }
}

template <class Facts>
void Environment::insert_initial(const Facts& facts) {
  std::size_t values = 0;
  for (const auto& f : facts) values += f.size();
  wm_.reserve(facts.size(), values);
  insert_ahead(facts.size(), [&](std::size_t i) { return std::span<const Value>(facts[i]); },
               [&](std::size_t i, const FactHash& h) { insert(facts[i], 0, false, &h); });
}

void Environment::adopt_initial(FactList& facts) {
  if (!wm_.can_adopt() || facts.values() >= 0xFFFFFFFFu) {  // offsets are 32 bits
    insert_initial(facts);
    return;
  }
  wm_.reserve(facts.size(), 0);
  wm_.adopt_fields(facts.take_values());
  auto offset = [&](std::size_t i) { return static_cast<std::uint32_t>(facts.begin_of(i)); };
  auto arity = [&](std::size_t i) { return static_cast<std::uint16_t>(facts.end_of(i) - facts.begin_of(i)); };
  insert_ahead(facts.size(), [&](std::size_t i) { return wm_.stored(offset(i), arity(i)); },
               [&](std::size_t i, const FactHash& h) {
                 auto r = wm_.insert_stored(offset(i), arity(i), h);
                 if (r.inserted) admitted(r, wm_.fields(r.id), false);
               });
}

WorkingMemory::Insert Environment::insert(std::span<const Value> fields, std::uint64_t tag, bool record, const FactHash* known) {
  auto r = wm_.insert(fields, tag, known);
  if (r.inserted) admitted(r, fields, record);
  return r;
}

void Environment::admitted(WorkingMemory::Insert r, std::span<const Value> fields, bool record, bool tell) {
  sums_.fact(wm_.hashes(r.id), 1);
  if (tracker_ && tell) tracker_->count(fields, wm_.hashes(r.id), 1);
  std::size_t log = delta_ ? delta_->log_mark() : 0;
  if (delta_) delta_->on_insert(r.id);
  if (record) this->record(Inserted{r.id, r.revived, log});
}

void Environment::erase(FactId f, bool record) {
  if (!wm_.alive(f)) return;
  auto fields = wm_.fields(f);
  FactHash h = wm_.hashes(f);
  bool hold = record && trail_on_;  // held for the undo (or an add of the same fields)
  if (hold) trail_.push_back(Erased{wm_.tag(f), f, delta_ ? delta_->log_mark() : 0});
  sums_.fact(h, -1);
  if (tracker_) tracker_->count(fields, h, -1);
  if (delta_) {
    if (hold) delta_->on_hold(f);
    else delta_->on_erase(f);
  }
  wm_.erase(f, hold ? WorkingMemory::Keep::Entry : WorkingMemory::Keep::Nothing);
}

// (Inlined into both undos: a call at each was 0.4% of a native search node.)
[[gnu::always_inline]] inline void Environment::unadmit(FactId id, std::size_t log, WorkingMemory::Keep keep, bool tell) {
  sums_.fact(wm_.hashes(id), -1);
  if (tracker_ && tell) tracker_->count(wm_.fields(id), wm_.hashes(id), -1);
  if (delta_) {
    if (keep == WorkingMemory::Keep::Entry) delta_->undo_insert_held(id, log);
    else delta_->undo_insert(id, log);
  }
  wm_.erase(id, keep);
}

void Environment::undo(const Inserted& x) {
  if (!wm_.alive(x.id)) throw std::logic_error("environment: an undone insert finds its fact gone");
  unadmit(x.id, x.log, x.revived ? WorkingMemory::Keep::Entry : WorkingMemory::Keep::Nothing, true);
}

void Environment::undo(const Erased& x) {
  if (!wm_.revive(x.id, x.tag)) throw std::logic_error("environment: an undone erase finds its fact not held");
  FactHash h = wm_.hashes(x.id);
  sums_.fact(h, 1);
  if (tracker_) tracker_->count(wm_.fields(x.id), h, 1);
  if (delta_) delta_->undo_erase(x.id, x.log);
}

void Environment::undo(const Arrived& x) {
  // The tracker is told only of a fact that had arrived as a duplicate (it comes back): one that
  // came in goes back to the delayed list, which is no change to it.
  if (x.id.valid()) {
    if (!wm_.alive(x.id)) throw std::logic_error("environment: an undone arrival finds its fact gone");
    // Held again, or out with its fields left: they are the delayed entry's again.
    unadmit(x.id, x.log, x.revived ? WorkingMemory::Keep::Entry : WorkingMemory::Keep::Fields, false);
  }
  delayed_back(x.key, x.pending, !x.id.valid());
}

void Environment::fire(const Activation& a, EvaluatedFiring& out) {
  evaluate_firing(rs_, wm_, a, out, &shapes_[a.rule.index()]);
  apply(a, out);
}

void Environment::evaluate(const Activation& a, EvaluatedFiring& out) const {
  evaluate_firing(rs_, wm_, a, out, &shapes_[a.rule.index()]);
}

void Environment::apply(const Activation& a, const EvaluatedFiring& out) {
  // The adds' index entries are fetched while the deletes run.
  boost::container::small_vector<FactHash, 4> hashes;
  if (out.delay == Time())
    for (const auto& fields : out.adds) {
      hashes.push_back(fact_hash(fields));
      wm_.prefetch(hashes.back().main);
    }
  for (FactId d : out.deletes) erase(d, true);
  if (out.delay == Time()) {
    for (std::size_t i = 0; i < out.adds.size(); ++i) insert(out.adds[i], 0, true, &hashes[i]);
    return;
  }
  if (out.adds.empty()) return;
  const Time due = arrival_time(rs_.rule(a.rule), now_, out.delay);  // one for all the adds
  for (const auto& fields : out.adds) {
    auto key = std::pair(due, seq_++);
    delayed_in(key, fields);
    record(DelayedIn{key});
  }
}

void Environment::periodic_activations(std::vector<Activation>& out) const {
  out.clear();
  if (!periodic_rules_) return;  // (asked twice at every time step)
  if (naive_) {
    out = naive_->activations(wm_, true);
    return;
  }
  if (delta_->recomputes()) return delta_->activations(true, out);
  for (std::size_t r = 0; r < rs_.rules.size(); ++r)
    if (rs_.rules[r].unconditional)
      agenda_.for_each_periodic([&](Agenda::Handle h) {
        if (agenda_.get(h).rule.index() == r) out.push_back(agenda_.get(h));
      });
}

bool Environment::advance(std::vector<PeriodicFiring>* periodic) {
  Time next = delayed_.empty() ? Time::infinity() : delayed_.begin()->first.first;
  // An unconditional rule's tick is a next instant only while it has a match to fire.
  periodic_activations(periodic_);
  for (const Activation& a : periodic_) next = std::min(next, ticks_[a.rule.index()]);
  if (!next.finite()) return false;
  record(TimeWas{now_});
  now_ = next;
  while (!delayed_.empty() && delayed_.begin()->first.first <= now_) {
    auto it = delayed_.begin();
    Key key = it->first;
    // The fact takes its fields where they lie; under the trail, the arrival is one entry. The
    // tracker counts the state and the delayed list together: a fact that comes in is no change
    // to it, one that is already there (a duplicate, dropped) leaves.
    Pending p = delayed_out(it, false);
    std::size_t log = delta_ ? delta_->log_mark() : 0;
    auto r = wm_.insert_stored(p.offset, p.arity, p.hash);
    if (r.inserted) admitted(r, wm_.fields(r.id), false, false);
    else if (tracker_) tracker_->count(wm_.stored(p.offset, p.arity), p.hash, -1);
    if (trail_on_) trail_.push_back(Arrived{key, p, r.inserted ? r.id : FactId(), r.revived, log});
    else if (!r.inserted) wm_.release(p.offset, p.arity);
  }
  if (!periodic_rules_) return true;  // (a search advances at every other node)
  // Then the unconditional rules due now fire, each match that holds now (the facts due at this
  // instant included, as in a chain run), in agenda order.
  periodic_activations(periodic_);
  // Each one's facts' tags now, level by level (0 at a `not`): a match still holds at its firing
  // when its facts are these, not others that came under reused ids since.
  periodic_tags_.clear();
  for (const Activation& a : periodic_)
    for (FactId f : a.facts) periodic_tags_.push_back(f.valid() ? wm_.tag(f) : 0);
  EvaluatedFiring e;
  for (std::size_t r = 0; r < rs_.rules.size(); ++r) {
    if (!rs_.rules[r].unconditional || ticks_[r] > now_) continue;
    const Rule& rule = rs_.rules[r];
    Time period = plan_period(rule);
    record(TickWas{r, ticks_[r]});
    ticks_[r] = first_tick_from(ticks_[r], period, now_);
    if (ticks_[r] == now_) {
      const std::uint64_t* tags = periodic_tags_.data();
      for (const Activation& a : periodic_) {
        const std::uint64_t* was = tags;  // its facts' tags when listed
        tags += a.facts.size();
        if (a.rule.index() == r) {
          // The same match still holds: its facts are there, not others under reused ids.
          bool alive = true;
          for (std::size_t l = 0; l < a.facts.size(); ++l) {
            FactId f = a.facts[l];
            alive = alive && (!f.valid() || (wm_.alive(f) && wm_.tag(f) == was[l]));
          }
          if (!alive) continue;
          if (!periodic) {
            fire(a, e);
            continue;
          }
          PeriodicFiring& p = periodic->emplace_back();
          p.activation = a;
          for (FactId f : a.facts)
            p.matched.push_back(f.valid() ? std::vector<Value>(wm_.fields(f).begin(), wm_.fields(f).end()) : std::vector<Value>{});
          fire(a, e);
          p.actions = e.actions.vectors();
          p.delay = e.delay;
        }
      }
      ticks_[r] += period;
    }
  }
  return true;
}

void Environment::delayed_in(Key key, std::span<const Value> fields) {
  FactHash h = fact_hash(fields);
  delayed_back(key, Pending{wm_.store(fields), static_cast<std::uint16_t>(fields.size()), h, HashSums::delayed_terms(key.first, h)});
}

void Environment::delayed_back(Key key, const Pending& p, bool tell) {
  sums_.add_delayed(p.terms, 1);
  if (tracker_ && tell) tracker_->count(wm_.stored(p.offset, p.arity), p.hash, 1);
  auto at = delayed_.end();
  while (at != delayed_.begin() && key < std::prev(at)->first) --at;
  delayed_.emplace(at, key, p);
}

Environment::Pending Environment::delayed_out(Delayed::iterator it, bool tell) {
  Pending p = it->second;
  sums_.add_delayed(p.terms, -1);
  if (tracker_ && tell) tracker_->count(wm_.stored(p.offset, p.arity), p.hash, -1);
  delayed_.erase(it);
  return p;
}

void Environment::track(FactCounter& e) {
  tracker_ = &e;
  for (std::size_t id = 0; id < wm_.id_bound(); ++id)
    if (FactId f = FactId::from_index(id); wm_.alive(f)) e.count(wm_.fields(f), wm_.hashes(f), 1);
  for (const auto& [key, p] : delayed_) e.count(wm_.stored(p.offset, p.arity), p.hash, 1);
}

void Environment::undo(Mark m) {
  while (trail_.size() > m) {
    // Undone in place (an undo records nothing), then popped.
    std::visit([&](const auto& x) {
      using T = std::decay_t<decltype(x)>;
      if constexpr (std::is_same_v<T, Inserted> || std::is_same_v<T, Erased> || std::is_same_v<T, Arrived>) {
        undo(x);
      } else if constexpr (std::is_same_v<T, DelayedIn>) {
        auto at = std::lower_bound(delayed_.begin(), delayed_.end(), x.key, [](const auto& e, const Key& k) { return e.first < k; });
        Pending p = delayed_out(at);
        wm_.release(p.offset, p.arity);
      } else if constexpr (std::is_same_v<T, TimeWas>) {
        now_ = x.time;
      } else {
        ticks_[x.rule] = x.time;
      }
    }, trail_.back());
    trail_.pop_back();
  }
}

}  // namespace fas
