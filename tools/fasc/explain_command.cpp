// fasc explain RULES...: for each rule, whether it is enabled, and for one that is not, the
// first condition that fails after the longest partial match, with the facts that came closest
// (runtime/explain). The state is the initial environment, a point of the chain run, or a point
// of a schedule replayed (fasc replay's semantics).
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "engine/chain_session.h"
#include "engine/replay.h"
#include "explain/explain.h"
#include "explain_text.h"
#include "json_shape.h"
#include "option_checks.h"
#include "rule_set_input.h"
#include "schedule_file.h"

namespace fas::cli {

namespace {

struct ExplainArgs {
  RuleSetInputs in;
  std::optional<std::uint64_t> after;  // --after N: after N firings of the chain run
  std::optional<double> at;            // --at T: after the chain run's firings up to time T
  std::string schedule;                // --schedule FILE: a plan's point instead of the chain run's
  std::vector<std::string> rules;      // --rule NAME: only these
  bool json = false;
};

// Runs the chain to the point the options name. Returns the firings done.
std::uint64_t run_to_point(ChainSession& s, const ExplainArgs& a, Time at) {
  std::uint64_t fired = 0;
  for (;;) {
    if (a.after && fired >= *a.after) break;
    if (a.at && s.agenda().empty() && s.next_event() > at) break;
    if (!a.after && !a.at) break;
    if (!s.step()) break;
    ++fired;
  }
  return fired;
}

int run_explain(const ExplainArgs& a, const GlobalOptions& global) {
  int status = kExitOk;
  auto rs = load_rule_set_input(a.in, global, status);
  if (!rs) return status;
  Time at;
  if (a.at) {
    auto t = Time::from_units(*a.at);
    if (!t || *a.at < 0) {
      std::cerr << fmt::format("fasc: error: --at {}: a time of at least 0\n", *a.at);
      return kExitUsage;
    }
    at = *t;
  }
  for (const std::string& name : a.rules) {
    bool found = false;
    for (const Rule& r : rs->rules) found = found || r.name == name;
    if (!found) {
      std::cerr << fmt::format("fasc: error: --rule {}: the rule set has no rule of that name\n", name);
      return kExitUsage;
    }
  }
  // The state: a point of the chain run, or of a schedule replayed.
  WorkingMemory plan_facts;
  std::optional<ChainSession> session;
  StateSummary where;
  std::vector<std::size_t> on_agenda;
  PendingList pending;
  if (!a.schedule.empty()) {
    SymbolTable symbols = rs->symbols;
    auto parsed = read_schedule(a.schedule, *rs, symbols, global, status);
    if (!parsed) return status;
    std::vector<ReplayStep> steps;
    for (const ParsedStep& p : *parsed)
      if ((!a.after || steps.size() < *a.after) && (!a.at || p.step.time <= at)) steps.push_back(p.step);
    ReplayResult r;
    try {
      r = replay_schedule(*rs, steps, false);
    } catch (const RunError& e) {
      std::cerr << fmt::format("fasc: error: {}\n", e.what());
      return kExitRunError;
    }
    if (r.failure != ReplayResult::Failure::None && r.failure != ReplayResult::Failure::GoalUnmet) {
      std::cerr << fmt::format("{}: error: step {} of the schedule cannot be replayed (fasc replay says why)\n", a.schedule,
                               r.failed + 1);
      return kExitNoSchedule;
    }
    for (const auto& f : r.facts) plan_facts.insert(f);
    pending = std::move(r.pending);
    where = {r.makespan, r.fired.size(), plan_facts.size(), pending.size()};
  } else {
    session.emplace(rs);
    std::uint64_t fired = 0;
    try {
      fired = run_to_point(*session, a, at);
    } catch (const RunError& e) {
      std::cerr << fmt::format("fasc: error: the chain run stopped at time {}: {}\n", session->time().text(), e.what());
      return kExitRunError;
    }
    on_agenda = agenda_counts(*rs, session->agenda());
    pending = session->pending_facts();
    where = {session->time(), fired, session->facts().size(), session->pending()};
  }
  const WorkingMemory& facts = session ? session->facts() : plan_facts;
  std::vector<Explanation> all = explain_rules(*rs, facts, pending);
  std::vector<Explanation> shown;
  for (Explanation& e : all)
    if (a.rules.empty() || std::find(a.rules.begin(), a.rules.end(), e.name) != a.rules.end()) shown.push_back(std::move(e));
  for (Explanation& g : explain_goal(*rs, facts, pending)) shown.push_back(std::move(g));
  if (a.json) {
    nlohmann::json j = explanations_json(*rs, where, shown, on_agenda);
    std::cout << j.dump() << "\n";
  } else {
    std::cout << explanations_text(*rs, where, shown, on_agenda);
  }
  return kExitOk;
}

}  // namespace

Command add_explain(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ExplainArgs>();
  CLI::App* sub = app.add_subcommand("explain", "why each rule is or is not enabled, and what the goal lacks");
  args->in.add_options(*sub, "the .fas and .aog files, or one .fasb");
  auto* after = sub->add_option("--after", args->after, "explain after this many firings of the chain run")
                    ->check(integer_in(0, std::uint64_t{1} << 62))
                    ->type_name("N");
  sub->add_option("--at", args->at, "explain after the chain run's firings up to this time")->type_name("TIME")->excludes(after);
  sub->add_option("--schedule", args->schedule,
                  "explain at a point of this schedule (fasc run --json's), not of the chain run: after --after N of its "
                  "steps, or its steps up to --at TIME (all by default)")
      ->check(non_empty_path())
      ->type_name("FILE");
  sub->add_option("--rule", args->rules, "explain only this rule (repeatable); the goal is always explained")->type_name("NAME");
  sub->add_flag("--json", args->json, "print JSON (docs/json.md)");
  return {sub, [args, &global] { return run_explain(*args, global); }};
}

}  // namespace fas::cli
