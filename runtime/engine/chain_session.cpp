#include "engine/chain_session.h"

#include <deque>

#include "engine/environment.h"

namespace fas {

// Chain mode on the environment core: no trail, refraction, the unconditional firings of a
// tick handed out one per step.
struct ChainSession::Impl {
  std::shared_ptr<const CompiledRules> rs;
  Environment env;
  std::vector<PeriodicFiring> ticked;
  std::deque<ChainFiring> due;  // the unconditional firings of the last time update, not yet returned
  EvaluatedFiring scratch;

  explicit Impl(std::shared_ptr<const CompiledRules> r) : rs(std::move(r)), env(*rs, MatchKind::Incremental, Trail::Off) {}

  ChainFiring fire(Agenda::Handle h) {
    const Activation& a = env.agenda().get(h);
    ChainFiring f;
    f.time = env.time();
    f.rule = a.rule;
    f.facts.assign(a.facts.begin(), a.facts.end());
    for (FactId id : f.facts)
      f.matched.push_back(id.valid() ? std::vector<Value>(env.facts().fields(id).begin(), env.facts().fields(id).end())
                                     : std::vector<Value>{});
    Activation fired = a;  // the agenda's entry goes with its match
    env.evaluate(fired, scratch);
    f.actions = scratch.actions;
    f.delay = scratch.delay;
    env.retire(h);
    env.apply(fired, scratch);
    return f;
  }
};

ChainSession::ChainSession(std::shared_ptr<const CompiledRules> rules) : impl_(std::make_unique<Impl>(std::move(rules))) {}

ChainSession::~ChainSession() = default;

const CompiledRules& ChainSession::rules() const { return *impl_->rs; }
const WorkingMemory& ChainSession::facts() const { return impl_->env.facts(); }
const Agenda& ChainSession::agenda() const { return impl_->env.agenda(); }
Time ChainSession::time() const { return impl_->env.time(); }
bool ChainSession::goal_holds() const { return impl_->env.goal_holds(); }
std::size_t ChainSession::pending() const {
  std::size_t n = 0;
  for ([[maybe_unused]] auto fields : impl_->env.pending_facts()) ++n;
  return n;
}

std::vector<std::pair<Time, std::vector<Value>>> ChainSession::pending_facts() const {
  std::vector<std::pair<Time, std::vector<Value>>> out;
  impl_->env.for_each_pending([&](Time t, std::span<const Value> f) { out.emplace_back(t, std::vector<Value>(f.begin(), f.end())); });
  return out;
}

Time ChainSession::next_event() const { return impl_->env.next_event(); }

std::uint64_t ChainSession::state_key() const { return impl_->env.relative_hash(); }

WorkingMemory::Insert ChainSession::assert_fact(std::span<const Value> fields) { return impl_->env.assert_fact(fields); }
bool ChainSession::retract_fact(FactId id) { return impl_->env.retract_fact(id); }

std::optional<ChainFiring> ChainSession::step() {
  Impl& s = *impl_;
  for (;;) {
    // The unconditional firings of the last tick go first (done by the time update, in order).
    if (!s.due.empty()) {
      ChainFiring f = std::move(s.due.front());
      s.due.pop_front();
      return f;
    }
    if (auto best = s.env.agenda().best()) return s.fire(*best);
    Time at = s.env.next_event();
    s.ticked.clear();
    if (!s.env.advance(&s.ticked)) return std::nullopt;
    for (PeriodicFiring& p : s.ticked) {
      ChainFiring f;
      f.time = at;
      f.rule = p.activation.rule;
      f.facts.assign(p.activation.facts.begin(), p.activation.facts.end());
      f.matched = std::move(p.matched);
      f.actions = std::move(p.actions);
      f.delay = p.delay;
      s.due.push_back(std::move(f));
    }
  }
}

}  // namespace fas
