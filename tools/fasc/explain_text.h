// How fasc prints explanations (runtime/explain): `fasc explain`'s text and JSON, and the short
// form `fasc run` gives when a plan finds no schedule.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "detail/agenda.h"
#include "detail/compiled_rules.h"
#include "detail/search.h"
#include "explain/explain.h"
#include "fas/time.h"

namespace fas::cli {

// Where the explained state is.
struct StateSummary {
  Time time;
  std::uint64_t firings = 0;
  std::size_t facts = 0;
  std::size_t pending = 0;
};

// Per rule: its activations on the agenda (after refraction; unconditional rules' included).
// Explained with none (a plan's point, where nothing is refracted), every match is enabled.
std::vector<std::size_t> agenda_counts(const CompiledRules& rs, const Agenda& agenda);

std::string explanations_text(const CompiledRules& rs, const StateSummary& where, const std::vector<Explanation>& es,
                              const std::vector<std::size_t>& on_agenda);
nlohmann::json explanations_json(const CompiledRules& rs, const StateSummary& where, const std::vector<Explanation>& es,
                                 const std::vector<std::size_t>& on_agenda);
// One explanation's failing condition and its first reason, in a few lines indented by `indent`.
std::string explanation_brief(const CompiledRules& rs, const Explanation& e, const std::string& indent);

// Why a plan found no schedule (exit 5): nothing enabled at the start (the rules closest to
// enabled, each with what it lacks), or the goal's unmet condition at the deepest state reached.
std::string no_schedule_text(const CompiledRules& rs, const DeepestState& deepest);
nlohmann::json no_schedule_json(const CompiledRules& rs, const DeepestState& deepest);

}  // namespace fas::cli
