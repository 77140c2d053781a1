#include "fas/agenda.h"

#include <algorithm>
#include <stdexcept>

namespace fas {

Activation make_activation(const RuleSet& rs, const WorkingMemory& wm, RuleId rule,
                           std::span<const FactId> facts) {
  Activation a;
  a.rule = rule;
  a.priority = rs.rule(rule).priority;
  a.facts.assign(facts.begin(), facts.end());
  for (FactId f : facts)
    if (f.valid()) a.tags.push_back(wm.tag(f));
  std::sort(a.tags.begin(), a.tags.end(), std::greater<>());
  return a;
}

bool fires_before(const Activation& a, const Activation& b) {
  if (a.priority != b.priority) return a.priority > b.priority;
  std::size_t n = std::min(a.tags.size(), b.tags.size());
  for (std::size_t i = 0; i < n; ++i)
    if (a.tags[i] != b.tags[i]) return a.tags[i] > b.tags[i];
  if (a.tags.size() != b.tags.size()) return a.tags.size() > b.tags.size();
  if (a.rule != b.rule) return a.rule < b.rule;
  return std::lexicographical_compare(a.facts.begin(), a.facts.end(), b.facts.begin(), b.facts.end());
}

bool Agenda::Before::operator()(Handle a, Handle b) const {
  return fires_before(self->slots_[a].activation, self->slots_[b].activation);
}

Agenda::Handle Agenda::add(Activation a, bool periodic) {
  Handle h;
  if (!free_.empty()) {
    h = free_.back();
    free_.pop_back();
  } else {
    h = static_cast<Handle>(slots_.size());
    slots_.emplace_back();
  }
  slots_[h] = Slot{std::move(a), periodic, true};
  // Two activations of one rule with the same facts would be a matcher bug, not a user error.
  if (!(periodic ? periodic_ : order_).insert(h).second)
    throw std::logic_error("agenda: the same activation was added twice");
  return h;
}

void Agenda::retire(Handle h) {
  if (slots_[h].retired) return;
  (slots_[h].periodic ? periodic_ : order_).erase(h);
  slots_[h].retired = true;
}

void Agenda::remove(Handle h) {
  if (!slots_[h].retired) (slots_[h].periodic ? periodic_ : order_).erase(h);
  slots_[h].used = false;
  slots_[h].retired = false;
  slots_[h].activation.facts.clear();
  slots_[h].activation.tags.clear();
  free_.push_back(h);
}

std::optional<Agenda::Handle> Agenda::best() const {
  if (order_.empty()) return std::nullopt;
  return *order_.begin();
}

std::vector<Agenda::Handle> Agenda::ordered() const { return {order_.begin(), order_.end()}; }

std::vector<Agenda::Handle> Agenda::periodic(RuleId rule) const {
  std::vector<Handle> out;
  for (Handle h : periodic_)
    if (slots_[h].activation.rule == rule) out.push_back(h);
  return out;
}

}  // namespace fas
