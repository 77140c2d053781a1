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
  bool report_matched = true;  // ChainFiring::matched filled (set_report_matched)

  Impl(std::shared_ptr<const CompiledRules> r, FactList* init)
      : rs(std::move(r)), env(*rs, MatchKind::Incremental, Trail::Off, nullptr, init) {}

  Activation fired;  // the best activation, copied: the agenda's entry goes with its match

  void fire(Agenda::Handle h, ChainFiring& f) {
    fired = env.agenda().get(h);
    f.time = env.time();
    f.rule = fired.rule;
    f.facts.assign(fired.facts.begin(), fired.facts.end());
    f.matched.resize(report_matched ? f.facts.size() : 0);
    for (std::size_t l = 0; l < f.matched.size(); ++l) {
      f.matched[l].clear();
      if (f.facts[l].valid()) {
        auto fields = env.facts().fields(f.facts[l]);
        f.matched[l].assign(fields.begin(), fields.end());
      }
    }
    env.evaluate(fired, scratch);
    f.actions.resize(scratch.actions.size());
    for (std::size_t i = 0; i < scratch.actions.size(); ++i) f.actions[i].assign(scratch.actions[i].begin(), scratch.actions[i].end());
    f.delay = scratch.delay;
    env.retire(h);
    env.apply(fired, scratch);
  }
};

ChainSession::ChainSession(std::shared_ptr<const CompiledRules> rules) : impl_(std::make_unique<Impl>(std::move(rules), nullptr)) {}

ChainSession::ChainSession(std::shared_ptr<const CompiledRules> rules, FactList init)
    : impl_(std::make_unique<Impl>(std::move(rules), &init)) {}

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

void ChainSession::set_report_matched(bool on) { impl_->report_matched = on; }

std::uint64_t ChainSession::state_key() const { return impl_->env.relative_hash(); }

WorkingMemory::Insert ChainSession::assert_fact(std::span<const Value> fields) { return impl_->env.assert_fact(fields); }
bool ChainSession::retract_fact(FactId id) { return impl_->env.retract_fact(id); }

std::optional<ChainFiring> ChainSession::step() {
  ChainFiring f;
  if (!step(f)) return std::nullopt;
  return f;
}

bool ChainSession::step(ChainFiring& out) {
  Impl& s = *impl_;
  for (;;) {
    // The unconditional firings of the last tick go first (done by the time update, in order).
    if (!s.due.empty()) {
      out = std::move(s.due.front());
      s.due.pop_front();
      return true;
    }
    if (auto best = s.env.agenda().best()) {
      s.fire(*best, out);
      return true;
    }
    Time at = s.env.next_event();
    s.ticked.clear();
    if (!s.env.advance(&s.ticked)) return false;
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
