// fasc replay RULES... --schedule FILE.json: checks a schedule someone else made against the
// rules (runtime/engine/replay.h): each step enabled at its time, the goal holding at the end;
// the makespan, or the step that fails and why (the explanation of runtime/explain).
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "detail/run_error.h"
#include "engine/replay.h"
#include "explain/explain.h"
#include "explain_text.h"
#include "fact_text.h"
#include "json_shape.h"
#include "option_checks.h"
#include "rule_set_input.h"
#include "schedule_file.h"

namespace fas::cli {

namespace {

struct ReplayArgs {
  RuleSetInputs in;
  std::string schedule;
  bool json = false;
};

const char* failure_name(ReplayResult::Failure f) {
  switch (f) {
    case ReplayResult::Failure::None: return "none";
    case ReplayResult::Failure::TimeGoesBack: return "time-goes-back";
    case ReplayResult::Failure::NotEnabled: return "not-enabled";
    case ReplayResult::Failure::NoSuchAction: return "no-such-action";
    case ReplayResult::Failure::GoalUnmet: return "goal-unmet";
  }
  return "none";
}

int run_replay(const ReplayArgs& a, const GlobalOptions& global) {
  int status = kExitOk;
  auto rs = load_rule_set_input(a.in, global, status);
  if (!rs) return status;
  SymbolTable symbols = rs->symbols;  // a schedule's unknown symbols match nothing
  auto parsed_steps = read_schedule(a.schedule, *rs, symbols, global, status);
  if (!parsed_steps) return status;
  const std::vector<ParsedStep>& parsed = *parsed_steps;
  std::vector<ReplayStep> steps;
  for (const ParsedStep& p : parsed) steps.push_back(p.step);
  ReplayResult r;
  try {
    r = replay_schedule(*rs, steps);
  } catch (const RunError& e) {
    std::cerr << fmt::format("fasc: error: {}\n", e.what());
    return kExitRunError;
  }

  // The explanation of a failure: the failing rule's, or the goal's.
  std::vector<Explanation> why;
  if (r.failure == ReplayResult::Failure::NotEnabled || r.failure == ReplayResult::Failure::GoalUnmet) {
    WorkingMemory wm;
    for (const auto& f : r.facts) wm.insert(f);
    if (r.failure == ReplayResult::Failure::GoalUnmet) why = explain_goal(*rs, wm, r.pending);
    else
      for (Explanation& e : explain_rules(*rs, wm, r.pending))
        if (e.name == rs->rule(steps[r.failed].rule).name) why.push_back(std::move(e));
  }
  const SymbolTable& syms = symbols;
  if (a.json) {
    nlohmann::json j;
    j["version"] = kJsonVersion;
    j["valid"] = r.ok();
    j["makespan"] = r.ok() ? nlohmann::json(r.makespan.units()) : nlohmann::json();
    j["steps"] = nlohmann::json::array();
    for (std::size_t i = 0; i < r.fired.size(); ++i)
      j["steps"].push_back({{"time", r.fired[i].time.units()}, {"rule", rs->rule(steps[i].rule).name},
                            {"actions", tuples_json(syms, r.fired[i].actions)}, {"duration", r.fired[i].duration.units()}});
    if (!r.ok()) {
      nlohmann::json f{{"kind", failure_name(r.failure)}, {"time", r.makespan.units()}};
      if (r.failure != ReplayResult::Failure::GoalUnmet) f["step"] = r.failed + 1;
      if (r.failure == ReplayResult::Failure::NoSuchAction) {
        f["offered"] = nlohmann::json::array();
        for (const auto& as : r.offered) f["offered"].push_back(tuples_json(syms, as));
      }
      if (!why.empty())
        f["explanation"] = explanations_json(*rs, {r.makespan, 0, r.facts.size(), 0}, why,
                                             {})[r.failure == ReplayResult::Failure::GoalUnmet ? "goal" : "rules"];
      j["failure"] = std::move(f);
    }
    std::cout << j.dump() << "\n";
  } else {
    std::cout << fmt::format("{:>4}  {:>8}  {:<14} {:<40} {}\n", "step", "time", "rule", "action", "duration");
    for (std::size_t i = 0; i < r.fired.size(); ++i) {
      std::string note;
      if (parsed[i].duration && *parsed[i].duration != r.fired[i].duration)
        note = fmt::format("  (the schedule says {})", parsed[i].duration->text());
      std::cout << fmt::format("{:>4}  {:>8}  {:<14} {:<40} {}{}\n", i + 1, r.fired[i].time.text(), rs->rule(steps[i].rule).name,
                               actions_text(syms, r.fired[i].actions), r.fired[i].duration.text(), note);
    }
    std::string rule = r.failure == ReplayResult::Failure::GoalUnmet ? "" : rs->rule(steps[r.failed].rule).name;
    switch (r.failure) {
      case ReplayResult::Failure::None:
        std::cout << fmt::format("valid: {} steps; the goal holds at {}: makespan {}\n", steps.size(), r.makespan.text(),
                                 r.makespan.text());
        break;
      case ReplayResult::Failure::TimeGoesBack:
        std::cout << fmt::format("step {} at time {} comes before the time already reached, {}: steps are in time order\n",
                                 r.failed + 1, steps[r.failed].time.text(), r.makespan.text());
        break;
      case ReplayResult::Failure::NotEnabled:
        std::cout << fmt::format("step {} at time {}: rule {} is not enabled\n", r.failed + 1, r.makespan.text(), rule);
        for (const Explanation& e : why) std::cout << explanation_brief(*rs, e, "  ");
        break;
      case ReplayResult::Failure::NoSuchAction: {
        std::cout << fmt::format("step {} at time {}: rule {} is enabled, but none of its matches emits {}; they emit:\n",
                                 r.failed + 1, r.makespan.text(), rule, actions_text(syms, *steps[r.failed].actions));
        for (const auto& as : r.offered) std::cout << "  " << actions_text(syms, as) << "\n";
        break;
      }
      case ReplayResult::Failure::GoalUnmet:
        std::cout << fmt::format("the steps are done and their facts in at time {}, but the goal does not hold:\n",
                                 r.makespan.text());
        for (const Explanation& e : why) std::cout << explanation_brief(*rs, e, "  ");
        break;
    }
  }
  return r.ok() ? kExitOk : kExitNoSchedule;
}

}  // namespace

Command add_replay(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand("replay", "check a schedule against the rules: each step enabled, the goal reached");
  args->in.add_options(*sub, "the .fas and .aog files, or one .fasb");
  sub->add_option("--schedule", args->schedule, "the schedule: fasc run --json's output, or a JSON list of steps")
      ->required()
      ->check(non_empty_path())
      ->type_name("FILE");
  sub->add_flag("--json", args->json, "print JSON (docs/json.md)");
  return {sub, [args, &global] { return run_replay(*args, global); }};
}

}  // namespace fas::cli
