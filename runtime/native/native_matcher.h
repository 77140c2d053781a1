// The matcher seam's native side: one session's instance of a rule set's generated matcher
// (native/native_module.h). The module keeps its memories and reads the facts in the working
// memory; this class hands it each fact coming and going and turns the matches it reports into
// the agenda's activations, exactly as the RETE interpreter does (match/rete_matcher.h).
#pragma once

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "detail/working_memory.h"
#include "match/delta_matcher.h"
#include "native/native_module.h"

namespace fas {

class NativeMatcher final : public DeltaMatcher {
 public:
  // `recompute`: the module keeps its memories only, and the activations are joined at each ask
  // (DeltaMatcher::recomputes), not kept in `agenda`.
  NativeMatcher(const CompiledRules& rs, const WorkingMemory& wm, Agenda& agenda, bool recompute = false);
  ~NativeMatcher() override;

  void on_insert(FactId f) override;
  void on_erase(FactId f) override;
  void on_hold(FactId f) override;
  [[nodiscard]] std::size_t goal_matches() const override;
  void keep_log() override;
  [[nodiscard]] std::size_t log_mark() const override;
  void undo_insert(FactId f, std::size_t mark) override;
  void undo_insert_held(FactId f, std::size_t mark) override;
  void undo_erase(FactId f, std::size_t mark) override;
  [[nodiscard]] bool recomputes() const override { return recompute_; }
  void activations(bool periodic, std::vector<Activation>& out) const override;

 private:
  static std::uint32_t add(void* self, std::uint32_t rule, const std::uint32_t* facts);
  static void remove(void* self, std::uint32_t handle);
  static void suspend(void* self, std::uint32_t handle);
  static void resume(void* self, std::uint32_t handle);
  // The module reads the facts' fields in the working memory's pool: where it starts now, for
  // the module's next call (fasc_native_host::fields points here).
  void sync() const;
  [[nodiscard]] std::uint32_t arity(FactId f) const { return static_cast<std::uint32_t>(wm_.fields(f).size()); }

  const CompiledRules& rs_;
  const WorkingMemory& wm_;
  Agenda& agenda_;
  const fasc_native_module& api_;
  mutable const fasc_value* fields_;
  fasc_native_host host_;
  bool recompute_;
  void* matcher_;
  mutable ActivationSort sort_;  // recomputing: activations() puts its matches in order
};

}  // namespace fas
