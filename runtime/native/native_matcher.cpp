#include "native/native_matcher.h"

#include <type_traits>

namespace fas {

NativeMatcher::NativeMatcher(const CompiledRules& rs, const WorkingMemory& wm, Agenda& agenda, bool recompute)
    : rs_(rs), wm_(wm), agenda_(agenda), api_(rs.native->api()), fields_(reinterpret_cast<const fasc_value*>(wm.pool())),
      host_{this, &fields_, &NativeMatcher::add, &NativeMatcher::remove, &NativeMatcher::suspend, &NativeMatcher::resume},
      recompute_(recompute), matcher_(api_.create(&host_, recompute ? FASC_NATIVE_RECOMPUTE : 0u)) {}

NativeMatcher::~NativeMatcher() { api_.destroy(matcher_); }

namespace {
// A match's facts as the module gives them (a word per level) into `ids` (room for `levels`).
// FASC_NO_FACT is an invalid FactId's value, and a FactId is its word: the ids are the module's
// words, copied as they are (a match has a few: a loop, not a call of memcpy).
void copy_fact_ids(const std::uint32_t* words, std::size_t levels, FactId* ids) {
  static_assert(FactId::kInvalid == FASC_NO_FACT && sizeof(FactId) == sizeof(std::uint32_t) &&
                std::is_trivially_copyable_v<FactId>);
  for (std::size_t l = 0; l < levels; ++l) ids[l] = FactId(words[l]);
}
}  // namespace

std::uint32_t NativeMatcher::add(void* self, std::uint32_t rule, const std::uint32_t* facts) {
  auto& m = *static_cast<NativeMatcher*>(self);
  const Rule& r = m.rs_.rules[rule];
  return m.agenda_.add(m.rs_, RuleId::from_index(rule), r.levels, r.unconditional,
                       [&](FactId* out) { copy_fact_ids(facts, r.levels, out); });
}

void NativeMatcher::remove(void* self, std::uint32_t handle) { static_cast<NativeMatcher*>(self)->agenda_.remove(handle); }

void NativeMatcher::suspend(void* self, std::uint32_t handle) { static_cast<NativeMatcher*>(self)->agenda_.suspend(handle); }
void NativeMatcher::resume(void* self, std::uint32_t handle) { static_cast<NativeMatcher*>(self)->agenda_.resume(handle); }

// The layouts are asserted equal (native_module.h).
void NativeMatcher::sync() const { fields_ = reinterpret_cast<const fasc_value*>(wm_.pool()); }

void NativeMatcher::on_insert(FactId f) {
  sync();
  api_.insert(matcher_, f.value, wm_.offset(f), arity(f));
}

void NativeMatcher::on_erase(FactId f) {
  sync();
  api_.erase(matcher_, f.value, 0);
}

void NativeMatcher::on_hold(FactId f) {
  sync();
  api_.erase(matcher_, f.value, 1);
}

std::size_t NativeMatcher::goal_matches() const {
  sync();
  return api_.goal_matches(matcher_);
}

void NativeMatcher::activations(bool periodic, std::vector<Activation>& out) const {
  std::uint64_t words = 0;
  sync();
  const std::uint32_t* m = api_.matches(matcher_, periodic ? 1 : 0, &words);
  out.clear();
  for (const std::uint32_t* end = m + words; m < end;) {
    std::uint32_t rule = *m++;
    std::uint32_t levels = rs_.rules[rule].levels;
    Activation& a = out.emplace_back();
    prepare_activation(a, rs_, RuleId::from_index(rule), levels);
    copy_fact_ids(m, levels, a.facts.data());
    m += levels;
  }
  sort_(out, wm_);
}

void NativeMatcher::keep_log() { api_.keep_log(matcher_); }

// A recomputing module keeps no matches, so nothing to log (its log stays empty): the mark is 0,
// without the call (four and a half a search node).
std::size_t NativeMatcher::log_mark() const { return recompute_ ? 0 : api_.log_mark(matcher_); }

void NativeMatcher::undo_insert(FactId f, std::size_t mark) {
  sync();
  api_.uninsert(matcher_, f.value, mark, 0);
}

void NativeMatcher::undo_insert_held(FactId f, std::size_t mark) {
  sync();
  api_.uninsert(matcher_, f.value, mark, 1);
}

void NativeMatcher::undo_erase(FactId f, std::size_t mark) {
  sync();
  api_.unerase(matcher_, f.value, wm_.offset(f), arity(f), mark);
}

}  // namespace fas
