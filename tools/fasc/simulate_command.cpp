// fasc simulate: the rule set's cell run on a scenario under a policy (docs/simulation.md).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "interrupt.h"
#include "option_checks.h"
#include "output_file.h"
#include "engine/chain_session.h"
#include "detail/simulate.h"
#include "json_shape.h"
#include "rule_set_input.h"

namespace fas::cli {

namespace {

struct SimulateArgs {
  RuleSetInputs in;
  std::string scenario, policy = "search", gantt, report;
  SimulateOptions sim;
  double until = 0;
  bool json = false, timing = false, trace = false;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

double share(Time part, Time whole) { return whole > Time() ? part.units() / whole.units() : 0; }

int print_report(const CompiledRules& rs, const SimReport& r, const SimulateArgs& a) {
  if (a.json) {
    nlohmann::ordered_json j;
    j["version"] = kJsonVersion;
    j["policy"] = a.policy;
    j["seed"] = a.sim.seed;
    j["completed"] = r.completed;
    j["stopped"] = r.stopped;
    j["end"] = r.end.units();
    j["products"] = r.units.size();
    j["finished"] = r.finished();
    j["throughput"] = r.end > Time() ? static_cast<double>(r.finished()) / r.end.units() : 0.0;
    j["flow_mean"] = r.mean_flow().units();
    j["flow_max"] = r.max_flow().units();
    j["buffer_mean"] = r.buffer_mean;
    j["buffer_max"] = r.buffer_max;
    j["robots"] = nlohmann::ordered_json::array();
    for (const RobotUse& u : r.robots)
      j["robots"].push_back({{"robot", u.robot}, {"busy", share(u.busy, r.end)}, {"productive", share(u.productive, r.end)},
                             {"blocked", share(u.blocked, r.end)}, {"idle", share(u.idle, r.end)}});
    j["decisions"] = r.decisions;
    j["searched"] = r.searched;
    j["proven"] = r.proven;
    j["waits"] = r.waits;
    j["nodes"] = r.nodes;
    j["firings"] = r.firings.size();
    if (a.timing)
      j["latency_ms"] = {{"p50", percentile(r.latency_ms, 0.5)}, {"p99", percentile(r.latency_ms, 0.99)},
                         {"max", percentile(r.latency_ms, 1)}};
    j["units"] = nlohmann::ordered_json::array();
    for (const UnitResult& u : r.units)
      j["units"].push_back({{"unit", u.unit}, {"product", u.product}, {"arrival", u.first_arrival.units()},
                            {"finished", u.finished.finite() ? nlohmann::ordered_json(u.finished.units()) : nlohmann::ordered_json()}});
    if (a.trace) {  // what a client replaying the run needs (tests/serve): the stream and the firings
      j["arrivals"] = nlohmann::ordered_json::array();
      for (const Arrival& ar : r.arrivals)
        j["arrivals"].push_back({{"at", ar.at.units()}, {"unit", ar.unit}, {"part", ar.part}, {"product", ar.product}});
      j["trace"] = nlohmann::ordered_json::array();
      for (const SimFiring& f : r.firings)
        j["trace"].push_back({{"start", f.start.units()}, {"rule", rs.rule(f.rule).name}, {"actions", tuples_json(r.symbols, f.actions)},
                              {"duration", f.duration.units()}, {"planned", f.planned.units()}});
    }
    std::cout << j.dump() << "\n";
  } else {
    if (a.trace)
      for (const SimFiring& f : r.firings)
        std::cout << fmt::format("{:>10}  {:<12} {:<40} {} (planned {})\n", f.start.text(), rs.rule(f.rule).name,
                                 f.action.empty() ? "-" : f.action, f.duration.text(), f.planned.text());
    std::cout << fmt::format("policy {}, seed {}: {} at {}\n", a.policy, a.sim.seed,
                             r.completed ? "completed" : "stopped (" + r.stopped + ")", r.end.text());
    std::cout << fmt::format("products {} of {} finished, throughput {:.4f} a time unit\n", r.finished(), r.units.size(),
                             r.end > Time() ? static_cast<double>(r.finished()) / r.end.units() : 0.0);
    std::cout << fmt::format("flow time mean {}, max {}\n", r.mean_flow().text(), r.max_flow().text());
    std::cout << fmt::format("buffer mean {:.3f}, max {}\n", r.buffer_mean, r.buffer_max);
    for (const RobotUse& u : r.robots)
      std::cout << fmt::format("robot {}: busy {:.1f}% (productive {:.1f}%), blocked {:.1f}%, idle {:.1f}%\n", u.robot,
                               100 * share(u.busy, r.end), 100 * share(u.productive, r.end), 100 * share(u.blocked, r.end),
                               100 * share(u.idle, r.end));
    std::cout << fmt::format("decisions {} (searched {}, proven {}, ended by the budget {}, waits {}), nodes {}\n", r.decisions,
                             r.searched, r.proven, r.searched - r.proven, r.waits, r.nodes);
    if (a.timing)
      std::cout << fmt::format("decision latency p50 {:.3f} ms, p99 {:.3f} ms, max {:.3f} ms\n", percentile(r.latency_ms, 0.5),
                               percentile(r.latency_ms, 0.99), percentile(r.latency_ms, 1));
  }
  for (auto [path, svg] : {std::pair{a.gantt, &gantt_svg}, std::pair{a.report, &report_svg}}) {
    if (path.empty()) continue;
    if (std::string why = write_file_atomically(path, svg(r)); !why.empty()) {
      std::cerr << fmt::format("fasc: error: {}\n", why);
      return kExitOutput;
    }
  }
  if (r.stopped == "interrupted") return kExitInterrupted;
  if (r.stopped == "dead-end") return kExitNoSchedule;
  if (r.stopped == "max-firings") return kExitBudget;
  return kExitOk;
}

}  // namespace

Command add_simulate(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "run the cell on a scenario of arrivals, the scheduler in the loop");
  args->in.add_options(*sub, "the .fas files (with their imports), or one compiled .fasb or native module (.so)");
  sub->add_option("--scenario", args->scenario, "the arrivals: a file of `TIME UNIT PART` lines or a `stream` line")
      ->required()
      ->check(non_empty_path())
      ->type_name("FILE");
  sub->add_option("--policy", args->policy,
                  "search (default): a bounded IDA* at each decision; priority: the agenda's best at once; fixed, "
                  "precedence: search under --sequence, --only; offline: search knowing the whole stream")
      ->check(CLI::IsMember({"search", "priority", "fixed", "precedence", "offline"}))
      ->type_name("POLICY");
  sub->add_option("--lookahead", args->sim.lookahead, "the parts in line the scheduler sees before they arrive (default 0)")
      ->check(integer_in(0, 1'000'000))
      ->type_name("K");
  sub->add_option("--decision-nodes", args->sim.decision_nodes, "nodes a decision's search may expand (default 1500)")
      ->check(integer_in(1, UINT64_MAX))
      ->type_name("N");
  sub->add_option("--decision-ms", args->sim.decision_ms,
                  "milliseconds a decision's search may take (no default: a time budget makes runs differ)")
      ->check(positive_seconds())
      ->type_name("MS");
  sub->add_option("--seed", args->sim.seed, "the durations' draws, and a stream's without its own seed (default 1)")
      ->check(integer_in(0, UINT64_MAX))
      ->type_name("N");
  sub->add_option("--until", args->until, "stop at this time, finished or not")->check(positive_seconds())->type_name("T");
  sub->add_option("--max-firings", args->sim.max_firings, "stop after this many firings (exit 3; default 10000000)")
      ->check(integer_in(1, UINT64_MAX))
      ->type_name("N");
  sub->add_flag("--json", args->json, "print the report as one JSON object");
  sub->add_flag("--timing", args->timing, "also report the decisions' wall time (which differs from run to run)");
  sub->add_flag("--trace", args->trace, "print each firing: time, rule, action, sampled and planned duration (with --json: "
                                       "the arrivals and the firings as arrays)");
  sub->add_option("--gantt", args->gantt, "draw the schedule: a lane per robot and for the buffer (SVG)")->type_name("FILE.svg");
  sub->add_option("--report", args->report, "draw utilisation and buffer occupancy (SVG)")->type_name("FILE.svg");
  return {sub, [args, &global] {
            SimulateArgs& a = *args;
            if (a.policy == "fixed" && a.in.sequence.empty()) {
              std::cerr << "fasc: error: --policy fixed takes its sequence from --sequence OPS\n";
              return kExitUsage;
            }
            if (a.policy == "precedence" && a.in.only.empty()) {
              std::cerr << "fasc: error: --policy precedence takes its ops from --only OPS\n";
              return kExitUsage;
            }
            int status = kExitOk;
            auto rs = load_rule_set_input(a.in, global, status);
            if (!rs) return status;
            if (!rs->goal && a.until <= 0) {
              std::cerr << "fasc: error: the rule set has no goal, so a simulation of it never completes; "
                           "give --until T to stop it\n";
              return kExitInputError;
            }
            std::uintmax_t too_large = 0;
            std::optional<std::string> text = read_file(a.scenario, global.max_input, too_large);
            if (!text) {
              if (too_large) std::cerr << fmt::format("{}: error: the scenario is {} bytes, past --max-input\n", a.scenario, too_large);
              else std::cerr << fmt::format("{}: error: cannot read the scenario (not a readable file)\n", a.scenario);
              return kExitInputError;
            }
            Scenario sc;
            try {
              sc = parse_scenario(*text, *rs, a.sim.seed);
            } catch (const ScenarioError& e) {
              if (e.line > 0) std::cerr << fmt::format("{}:{}:{}: error: {}\n", a.scenario, e.line, e.col, e.what());
              else std::cerr << fmt::format("{}: error: {}\n", a.scenario, e.what());
              return kExitInputError;
            }
            a.sim.policy = a.policy == "priority" ? Policy::Priority : a.policy == "offline" ? Policy::Offline : Policy::Search;
            if (a.until > 0) a.sim.until = Time::from_units(a.until).value_or(Time::infinity());
            InterruptScope interrupt;
            a.sim.interrupt = interrupt.flag();
            bool progress = isatty(STDERR_FILENO) && !a.json;
            if (progress)
              a.sim.on_progress = [](Time now, std::size_t done, std::size_t decisions) {
                std::cerr << fmt::format("\r  time {}, products done {}, decisions {}   ", now.text(), done, decisions) << std::flush;
              };
            try {
              SimReport r = simulate(*rs, sc, a.sim);
              if (progress) std::cerr << "\r" << std::string(60, ' ') << "\r";
              return print_report(*rs, r, a);
            } catch (const ScenarioError& e) {
              std::cerr << fmt::format("{}: error: {}\n", a.scenario, e.what());
              return kExitInputError;
            } catch (const RunError& e) {
              std::cerr << "fasc: run error: " << e.what() << "\n";
              return kExitRunError;
            }
          }};
}

}  // namespace fas::cli
