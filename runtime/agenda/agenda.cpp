#include "detail/agenda.h"

#include <algorithm>
#include <stdexcept>

namespace fas {

// Sized without value-initialising (then written): a chain run builds an activation for each
// match (Manners 128: 746,000).
void prepare_activation(Activation& a, const CompiledRules& rs, RuleId rule, std::size_t levels) {
  const Rule& r = rs.rule(rule);
  a.rule = rule;
  a.priority = r.priority;
  a.written = r.pattern_level;
  a.facts.resize(levels, boost::container::default_init);
}

Activation make_activation(const CompiledRules& rs, RuleId rule, std::span<const FactId> facts) {
  Activation a;
  prepare_activation(a, rs, rule, facts.size());
  std::copy(facts.begin(), facts.end(), a.facts.data());
  return a;
}

// Sorted by insertion: a match has a few facts, where std::sort's set-up costs more than the work.
std::size_t newest_tags(const Activation& a, const WorkingMemory& wm, std::uint64_t* out) {
  std::size_t n = 0;
  for (FactId f : a.facts) {
    if (!f.valid()) continue;
    std::uint64_t t = wm.tag(f);
    std::size_t i = n++;
    for (; i > 0 && out[i - 1] < t; --i) out[i] = out[i - 1];
    out[i] = t;
  }
  return n;
}

bool fires_before(const Activation& a, const Activation& b, const WorkingMemory& wm) {
  if (a.priority != b.priority) return a.priority > b.priority;
  // (The agenda's keys settle most comparisons before this: it is called on ties beyond them.)
  boost::container::small_vector<std::uint64_t, 16> ta(a.facts.size()), tb(b.facts.size());
  std::size_t na = newest_tags(a, wm, ta.data()), nb = newest_tags(b, wm, tb.data());
  for (std::size_t i = 0; i < std::min(na, nb); ++i)
    if (ta[i] != tb[i]) return ta[i] > tb[i];
  if (na != nb) return na > nb;
  return fires_before_same_tags(a, b);
}

// fires_before for a and b of one priority whose tags are the same.
bool fires_before_same_tags(const Activation& a, const Activation& b) {
  if (a.rule != b.rule) return a.rule < b.rule;
  for (std::uint16_t level : a.written)
    if (level < a.facts.size() && level < b.facts.size() && a.facts[level] != b.facts[level])
      return a.facts[level] < b.facts[level];
  return std::lexicographical_compare(a.facts.begin(), a.facts.end(), b.facts.begin(), b.facts.end());
}

// An activation with fewer tags has 0 for the missing one, and tags start at 1, so the longer
// list wins, as in fires_before.
ActivationKey activation_key(const Activation& a, const WorkingMemory& wm) {
  constexpr std::size_t kTags = ActivationKey::kTags;
  ActivationKey k{static_cast<std::uint64_t>(a.priority) ^ (std::uint64_t{1} << 63), {}};  // tags zeroed
  // The newest kTags by insertion, straight into the key (its empty places 0, older than any
  // tag): each tag from the end of the n placed so far, not from the key's end (a search's
  // activations have a few facts, and shifting them across the empty places was 2% of a node).
  std::size_t n = 0;
  for (FactId f : a.facts) {
    if (!f.valid()) continue;
    std::uint64_t t = wm.tag(f);
    std::size_t i;
    if (n < kTags) i = n++;
    else if (t <= k.tags[kTags - 1]) continue;  // older than all six kept
    else i = kTags - 1;
    for (; i > 0 && k.tags[i - 1] < t; --i) k.tags[i] = k.tags[i - 1];
    k.tags[i] = t;
  }
  return k;
}

bool fires_before(const ActivationKey& a, const Activation& x, const ActivationKey& b, const Activation& y, const WorkingMemory& wm) {
  constexpr std::size_t kTags = ActivationKey::kTags;
  if (a.priority != b.priority) return a.priority > b.priority;
  for (std::size_t i = 0; i < kTags; ++i)
    if (a.tags[i] != b.tags[i]) return a.tags[i] > b.tags[i];
  // Equal keys are equal tags when the key holds all of them: its last place is empty, or
  // neither has more levels than the key has places.
  if (a.tags[kTags - 1] == 0 || (x.facts.size() <= kTags && y.facts.size() <= kTags)) return fires_before_same_tags(x, y);
  return fires_before(x, y, wm);
}

void ActivationSort::operator()(std::vector<Activation>& acts, const WorkingMemory& wm) {
  if (acts.size() < 2) return;  // (a search's node has a few, often one)
  keys_.clear();
  for (std::size_t i = 0; i < acts.size(); ++i) keys_.emplace_back(activation_key(acts[i], wm), static_cast<std::uint32_t>(i));
  std::sort(keys_.begin(), keys_.end(),
            [&](const auto& a, const auto& b) { return fires_before(a.first, acts[a.second], b.first, acts[b.second], wm); });
  sorted_.resize(acts.size());
  for (std::size_t i = 0; i < keys_.size(); ++i) sorted_[i] = std::move(acts[keys_[i].second]);
  acts.swap(sorted_);
}

Agenda::Entry Agenda::entry(const Activation& a, Handle h) const { return {activation_key(a, wm_), h}; }

bool Agenda::Before::operator()(const Entry& a, const Entry& b) const {
  return fires_before(a.key, self->slots_[a.handle].activation, b.key, self->slots_[b.handle].activation, self->wm_);
}

Agenda::Handle Agenda::add(Activation a, bool periodic) {
  Handle h = slot_for(periodic);
  slots_[h].activation = std::move(a);
  return link(h, true);
}

Agenda::Handle Agenda::add(const CompiledRules& rs, RuleId rule, std::span<const FactId> facts, bool periodic) {
  return add(rs, rule, facts.size(), periodic, [&](FactId* out) { std::copy(facts.begin(), facts.end(), out); });
}

Agenda::Handle Agenda::slot_for(bool periodic) {
  Handle h;
  if (!free_.empty()) {
    h = free_.back();
    free_.pop_back();
  } else {
    h = static_cast<Handle>(slots_.size());
    slots_.emplace_back();
  }
  slots_[h].periodic = periodic;
  slots_[h].retired = false;
  return h;
}

Agenda::Handle Agenda::link(Handle h, bool fresh) {
  Slot& slot = slots_[h];
  bool periodic = slot.periodic;
  if (!periodic && kind_ == Kind::Flat) {
    // A search suspends and resumes an activation at every backtrack: its key is made when it
    // comes, and read again when it is resumed.
    if (fresh) {
      if (h >= flat_keys_.size()) flat_keys_.resize(h + 1);
      flat_keys_[h] = entry(slot.activation, h);
    }
    slot.pos = static_cast<std::uint32_t>(flat_.size());
    flat_.push_back(flat_keys_[h]);
    return h;
  }
  // Two activations of one rule with the same facts would be a matcher bug, not a user error.
  Order& order = periodic ? periodic_ : order_;
  Entry e = entry(slot.activation, h);
  slot.in_stack = false;
  if (!periodic) {
    Before before{this};
    if (stack_.empty() || before(e, stack_.back())) {
      slot.in_stack = true;
      slot.pos = static_cast<std::uint32_t>(stack_.size());
      stack_.push_back(e);
      return h;
    }
    if (!before(stack_.back(), e)) throw std::logic_error("agenda: the same activation was added twice");
  }
  // An activation of the newest fact most often goes first: inserted there without a descent.
  bool first = order.empty() || order.key_comp()(e, *order.begin());
  auto at = first ? order.insert(order.begin(), e) : order.insert(e).first;
  if (!first && at->handle != h) throw std::logic_error("agenda: the same activation was added twice");
  slot.at = at;
  return h;
}

void Agenda::unlink(Handle h) {
  Slot& slot = slots_[h];
  if (slot.periodic) {
    periodic_.erase(slot.at);
  } else if (kind_ == Kind::Flat) {
    Entry moved = flat_.back();
    flat_[slot.pos] = moved;
    slots_[moved.handle].pos = slot.pos;
    flat_.pop_back();
  } else if (!slot.in_stack) {
    order_.erase(slot.at);
  } else if (slot.pos + 1 == stack_.size()) {
    stack_.pop_back();
    drop_gone();
  } else {
    stack_[slot.pos].handle = kGone;
    ++stack_gone_;
    drop_gone();
  }
}

void Agenda::drop_gone() {
  while (!stack_.empty() && stack_.back().handle == kGone) {
    stack_.pop_back();
    --stack_gone_;
  }
  if (stack_gone_ < 64 || stack_gone_ * 2 < stack_.size()) return;
  std::size_t kept = 0;
  for (const Entry& e : stack_) {
    if (e.handle == kGone) continue;
    slots_[e.handle].pos = static_cast<std::uint32_t>(kept);
    stack_[kept++] = e;
  }
  stack_.resize(kept);
  stack_gone_ = 0;
}

void Agenda::retire(Handle h) {
  if (slots_[h].retired) return;
  unlink(h);
  slots_[h].retired = true;
}

void Agenda::remove(Handle h) {
  if (!slots_[h].retired) unlink(h);
  slots_[h].retired = false;
  slots_[h].activation.facts.clear();
  free_.push_back(h);
}

void Agenda::suspend(Handle h) {
  if (!slots_[h].retired) unlink(h);
}

void Agenda::resume(Handle h) {
  if (!slots_[h].retired) link(h, false);
}

std::optional<Agenda::Handle> Agenda::best() const {
  if (kind_ == Kind::Flat) {
    if (flat_.empty()) return std::nullopt;
    return std::min_element(flat_.begin(), flat_.end(), Before{this})->handle;
  }
  if (stack_.empty()) return order_.empty() ? std::nullopt : std::optional<Handle>(order_.begin()->handle);
  if (order_.empty() || Before{this}(stack_.back(), *order_.begin())) return stack_.back().handle;  // the back is never gone
  return order_.begin()->handle;
}

std::vector<Agenda::Handle> Agenda::ordered() const {
  std::vector<Handle> out;
  out.reserve(size());
  for_each_ordered([&](Handle h) { out.push_back(h); });
  return out;
}

std::vector<Agenda::Handle> Agenda::periodic(RuleId rule) const {
  std::vector<Handle> out;
  for (const Entry& e : periodic_)
    if (slots_[e.handle].activation.rule == rule) out.push_back(e.handle);
  return out;
}

}  // namespace fas
