// fasc explain RULES...: for each rule, whether it is enabled, and for one that is not, the
// first condition that fails after the longest partial match, with the facts that came closest
// (runtime/explain). The state is the initial environment, or a point of the chain run.
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "engine/chain_session.h"
#include "explain/explain.h"
#include "explain_text.h"
#include "json_shape.h"
#include "option_checks.h"
#include "rule_set_input.h"

namespace fas::cli {

namespace {

struct ExplainArgs {
  RuleSetInputs in;
  std::optional<std::uint64_t> after;  // --after N: after N firings of the chain run
  std::optional<double> at;            // --at T: after the chain run's firings up to time T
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
  ChainSession session(rs);
  std::uint64_t fired = 0;
  try {
    fired = run_to_point(session, a, at);
  } catch (const RunError& e) {
    std::cerr << fmt::format("fasc: error: the chain run stopped at time {}: {}\n", session.time().text(), e.what());
    return kExitRunError;
  }
  std::vector<Explanation> all = explain_rules(*rs, session.facts());
  std::vector<Explanation> shown;
  for (Explanation& e : all)
    if (a.rules.empty() || std::find(a.rules.begin(), a.rules.end(), e.name) != a.rules.end()) shown.push_back(std::move(e));
  for (Explanation& g : explain_goal(*rs, session.facts())) shown.push_back(std::move(g));
  std::vector<std::size_t> on_agenda = agenda_counts(*rs, session.agenda());
  StateSummary where{session.time(), fired, session.facts().size(), session.pending()};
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
  sub->add_option("--rule", args->rules, "explain only this rule (repeatable); the goal is always explained")->type_name("NAME");
  sub->add_flag("--json", args->json, "print JSON (docs/json.md)");
  return {sub, [args, &global] { return run_explain(*args, global); }};
}

}  // namespace fas::cli
