// fasc run FILE...: plans the schedule that reaches the goal earliest (--mode plan, the default),
// or runs the rule set as a production system and prints the trace (--mode chain).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string_view>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "interrupt.h"
#include "explain_text.h"
#include "fact_text.h"
#include "json_shape.h"
#include "network/static_facts.h"
#include "option_checks.h"
#include "detail/search.h"
#include "engine/chain_session.h"
#include "rule_set_input.h"

namespace fas::cli {

namespace {

struct RunArgs {
  RuleSetInputs in;
  std::string mode = "plan";
  long long max_firings = 1000000;
  bool loop_check = true;
  bool all_facts = false;
  bool json = false;
  std::string trace = "firings";
  bool facts = false;
  SearchOptions search;
  std::string match;  // empty: recompute with a native module, else incremental
};

// Brent's cycle detection on a chain run's states (ChainSession::state_key, with the number of
// activations still to fire, so that a firing that changes no fact is not a loop).
class LoopCheck {
 public:
  explicit LoopCheck(const ChainSession& s) : mark_(key(s)) {}
  // Empty, or the loop found: its rules and where it started.
  std::string after(const ChainSession& s, RuleId rule, long long firings) {
    std::uint64_t k = key(s);
    since_.push_back(rule);
    if (k == mark_) {
      std::vector<std::string> names;
      for (RuleId r : since_) {
        const std::string& n = s.rules().rule(r).name;
        if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
      }
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      return fmt::format("firing {} came back to the state after firing {}; the loop fires {} ({} firing{} a turn)", firings,
                         mark_at_, list, since_.size(), since_.size() == 1 ? "" : "s");
    }
    if (firings - mark_at_ == power_) {
      mark_ = k;
      mark_at_ = firings;
      power_ *= 2;
      since_.clear();
    }
    return {};
  }

 private:
  static std::uint64_t key(const ChainSession& s) { return s.state_key() ^ (s.agenda().size() * 0x9E3779B97F4A7C15ull); }
  std::uint64_t mark_;
  long long mark_at_ = 0, power_ = 1;
  std::vector<RuleId> since_;  // the firings since the checkpoint
};

class Printer {
 public:
  Printer(const CompiledRules& rs, const RunArgs& args) : rs_(rs), args_(args) {}

  void firing(const ChainFiring& f) {
    if (args_.trace == "none" || (args_.trace == "actions" && f.actions.empty())) return;
    const Rule& rule = rs_.rule(f.rule);
    bool matches = args_.trace == "matches";
    if (args_.json) {
      nlohmann::json j{{"time", f.time.units()}, {"rule", rule.name}, {"delay", f.delay.units()}};
      j["actions"] = tuples_json(rs_.symbols, f.actions);
      if (matches) {
        // The rule's conditions as written (the network may join them in another order).
        j["matches"] = nlohmann::json::array();
        for (std::uint16_t level : rule.pattern_level) {
          const auto& m = f.matched[level];
          j["matches"].push_back(m.empty() ? nlohmann::json() : tuple_json(rs_.symbols, m));
        }
        j["bindings"] = nlohmann::json::object();
        for (const VarInfo& v : rule.vars)
          if (v.name[0] != '$') j["bindings"][v.name] = value_json(rs_.symbols, f.matched[v.slot.level][v.slot.field]);
      }
      std::cout << j.dump() << "\n";
      return;
    }
    // The line is built in one buffer and written at once: a trace is a line per firing.
    // `{:>8}  {:<14} `: a time and a rule name are ASCII, so bytes are columns.
    line_.clear();
    std::string time = f.time.text();
    line_.append(time.size() < 8 ? 8 - time.size() : 0, ' ').append(time).append("  ").append(rule.name);
    line_.append(rule.name.size() < 14 ? 14 - rule.name.size() : 0, ' ') += ' ';
    if (f.actions.empty()) line_ += '-';
    for (std::size_t i = 0; i < f.actions.size(); ++i) {
      if (i) line_ += ' ';
      append_tuple(line_, rs_.symbols, f.actions[i]);
    }
    if (f.delay != Time()) line_.append("  delay ").append(f.delay.text());
    line_ += '\n';
    std::cout.write(line_.data(), static_cast<std::streamsize>(line_.size()));
    if (!matches) return;
    for (std::size_t i = 0; i < rule.pattern_level.size(); ++i) {
      const auto& m = f.matched[rule.pattern_level[i]];
      std::cout << fmt::format("{:>10}{}. {}\n", "", i + 1, m.empty() ? "not: nothing matches" : tuple_text(rs_.symbols, m));
    }
    std::string bindings;
    for (const VarInfo& v : rule.vars)
      if (v.name[0] != '$')
        bindings += fmt::format(" ?{}={}", v.name, f.matched[v.slot.level][v.slot.field].to_string(rs_.symbols));
    if (!bindings.empty()) std::cout << fmt::format("{:>10}{}\n", "", bindings.substr(1));
  }

  void goal(Time t) {
    if (args_.json) std::cout << nlohmann::json{{"time", t.units()}, {"goal", true}}.dump() << "\n";
    else std::cout << fmt::format("{:>8}  goal holds\n", t.text());
  }

  void end(const ChainSession& s, const std::string& why, long long firings, const std::string& loop = {}) {
    if (args_.json) {
      nlohmann::json j{{"end", why}, {"version", kJsonVersion}, {"time", s.time().units()}, {"firings", firings},
                       {"goal", s.goal_holds()}};
      if (!loop.empty()) j["loop"] = loop;
      if (args_.facts || args_.all_facts) j["facts"] = facts_json(s);
      std::cout << j.dump() << "\n";
      return;
    }
    std::string text = why == "quiescent" ? "nothing enabled, nothing pending"
                       : why == "max-firings" ? fmt::format("--max-firings {} reached", args_.max_firings)
                       : why == "loop"        ? "the run loops: " + loop
                                              : why;
    std::cout << fmt::format("end at {}: {}; {} firing{}\n", s.time().text(), text, firings, firings == 1 ? "" : "s");
    if (!args_.facts && !args_.all_facts) return;
    std::vector<FactId> shown = shown_facts(s);
    std::size_t left_out = s.facts().size() - shown.size();
    std::cout << fmt::format("facts at {} ({}{}):\n", s.time().text(), shown.size(),
                             left_out ? fmt::format("; {} static left out, --all-facts shows them", left_out) : "");
    line_.clear();
    for (FactId f : shown) {
      line_ += "  ";
      append_tuple(line_, rs_.symbols, s.facts().fields(f));
      line_ += '\n';
      if (line_.size() >= (std::size_t{1} << 16)) flush_line();
    }
    flush_line();
  }

 private:
  // The final facts: those a rule can change, or all (--all-facts).
  std::vector<FactId> shown_facts(const ChainSession& s) const {
    std::vector<FactId> out;
    for (FactId f : s.facts().by_tag())
      if (args_.all_facts || !static_.is_static(s.facts().fields(f))) out.push_back(f);
    return out;
  }

  nlohmann::json facts_json(const ChainSession& s) {
    nlohmann::json a = nlohmann::json::array();
    for (FactId f : shown_facts(s)) {
      auto fields = s.facts().fields(f);
      a.push_back(tuple_json(rs_.symbols, std::vector<Value>(fields.begin(), fields.end())));
    }
    return a;
  }

  void flush_line() {
    std::cout.write(line_.data(), static_cast<std::streamsize>(line_.size()));
    line_.clear();
  }

  const CompiledRules& rs_;
  const RunArgs& args_;
  StaticFacts static_{rs_};
  std::string line_;  // the text being printed, its room kept from line to line
};

std::string stop_text(const std::string& why) {
  return why == "interrupted" ? "the search was interrupted" : why + " was reached";
}

// What the makespan is known to be, in the words of docs/language.md ("What a plan proves").
std::string proof_text(const SearchResult& r) {
  switch (r.proof) {
    case Proof::Optimal: return "optimal";
    case Proof::OptimalNondelay: return "optimal-nondelay";
    case Proof::BestFound: break;
  }
  return fmt::format("best-found: {}; lower bound {}", stop_text(r.stopped_by), r.lower_bound.text());
}

int run_plan(const CompiledRules& rs, const RunArgs& args) {
  if (!rs.goal) {
    std::cerr << "fasc: error: the rule set has no `goal`, so there is no schedule to plan; "
                 "--mode chain runs it as a production system\n";
    return kExitInputError;
  }
  SearchOptions o = args.search;
  if (args.match == "recompute" && !rs.native) {
    std::cerr << "fasc: error: --match recompute joins a native module's memories: run with --native, or a module (NAME.so)\n";
    return kExitUsage;
  }
  o.match = args.match == "naive" ? MatchKind::Naive : args.match == "incremental" ? MatchKind::Incremental : MatchKind::Recompute;
  InterruptScope interrupt;
  o.interrupt = interrupt.flag();
  if (isatty(STDERR_FILENO)) {
    // On a terminal, a long search shows where it is, on one line rewritten once a second.
    o.on_progress = [](const SearchProgress& p) {
      std::fprintf(stderr, "\r\33[Kiteration %llu, bound %s, expanded %llu, %.0f nodes/s, %.0f s",
                   static_cast<unsigned long long>(p.iteration), p.bound.text().c_str(),
                   static_cast<unsigned long long>(p.expanded), p.seconds > 0 ? p.expanded / p.seconds : 0.0,
                   p.seconds);
    };
    o.on_progress_end = [] { std::fprintf(stderr, "\r\33[K"); };
  }
  SearchResult r = plan_schedule(rs, o);
  const SearchStats& st = r.stats;
  double rate = st.seconds > 0 ? static_cast<double>(st.expanded) / st.seconds : 0;
  if (args.json) {
    nlohmann::json j;
    j["version"] = kJsonVersion;
    j["makespan"] = r.found ? nlohmann::json(r.makespan.units()) : nlohmann::json();
    j["optimal"] = r.found && r.proof == Proof::Optimal;
    j["proof"] = r.found ? proof_name(r.proof) : "none";
    j["lower_bound"] = r.lower_bound.units();
    if (!r.stopped_by.empty()) j["stopped_by"] = r.stopped_by;
    if (!r.found && r.stopped_by.empty()) j["no_schedule"] = no_schedule_json(rs, r.deepest);
    j["schedule"] = nlohmann::json::array();
    for (const PlanStep& s : r.schedule)
      j["schedule"].push_back({{"time", s.time.units()}, {"rule", rs.rule(s.rule).name}, {"actions", tuples_json(rs.symbols, s.actions)},
                               {"duration", s.duration.units()}});
    j["stats"] = {{"iterations", st.iterations}, {"expanded", st.expanded}, {"generated", st.generated},
                  {"transposition_hits", st.tt_hits}, {"cycle_prunes", st.cycle_prunes},
                  {"commute_prunes", st.commute_prunes}, {"dive_expanded", st.dive_expanded}, {"hash_collisions", st.hash_collisions},
                  {"symmetry_prunes", st.symmetry_prunes}, {"seconds", st.seconds},
                  {"nodes_per_second", rate}, {"threads", st.threads}, {"thread_expanded", st.thread_expanded},
                  {"idle_share", st.idle_share}};
    std::cout << j.dump() << "\n";
  } else {
    if (r.found) {
      std::cout << fmt::format("{:>8}  {:<14} {:<40} {}\n", "time", "rule", "action", "duration");
      for (const PlanStep& s : r.schedule)
        std::cout << fmt::format("{:>8}  {:<14} {:<40} {}\n", s.time.text(), rs.rule(s.rule).name, actions_text(rs.symbols, s.actions),
                                 s.duration.text());
      std::cout << fmt::format("makespan {} ({})\n", r.makespan.text(), proof_text(r));
    } else {
      std::cout << (r.stopped_by.empty() ? std::string("no schedule reaches the goal\n")
                                         : fmt::format("no schedule found before {}; lower bound {}\n",
                                                       stop_text(r.stopped_by), r.lower_bound.text()));
      if (r.stopped_by.empty()) std::cout << no_schedule_text(rs, r.deepest);
    }
    std::cout << fmt::format(
        "iterations {}, expanded {}, generated {}, transposition hits {}, cycle prunes {}, commute prunes {}{}{}\n",
        st.iterations, st.expanded, st.generated, st.tt_hits, st.cycle_prunes, st.commute_prunes,
        args.search.symmetry ? fmt::format(", symmetry prunes {}", st.symmetry_prunes) : "",
        st.hash_collisions ? fmt::format(", hash collisions caught {}", st.hash_collisions) : "");
    std::cout << fmt::format("seconds {:.3f}, {:.0f} nodes/s\n", st.seconds, rate);
    if (std::any_of(st.thread_expanded.begin(), st.thread_expanded.end(), [](std::uint64_t n) { return n > 0; }))
      std::cout << fmt::format("threads {}, expanded by each in the split iterations {}, idle {:.0f}%\n", st.threads,
                               fmt::join(st.thread_expanded, " "), 100 * st.idle_share);
  }
  if (r.stopped_by == "interrupted") return kExitInterrupted;
  if (r.stopped_by == "max-memory") return kExitMemory;
  if (!r.found) return r.stopped_by.empty() ? kExitNoSchedule : kExitBudget;
  return r.proven() ? kExitOk : kExitBudget;
}

}  // namespace

Command add_run(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "run a rule set");
  args->in.add_options(*sub, "the .fas files (with their imports), or one compiled .fasb or native module (.so)");
  sub->add_option("--mode", args->mode,
                  "plan (the default): the schedule that reaches the goal earliest (IDA*); "
                  "chain: fire the best activation until nothing is enabled or pending")
      ->check(CLI::IsMember({"chain", "plan"}))
      ->type_name("MODE");
  sub->add_option("--max-firings", args->max_firings, "stop after this many firings (exit status 3; default 1000000)")
      ->check(integer_in(1, INT64_MAX))
      ->type_name("N");
  sub->add_flag("--json", args->json, "print JSON lines instead of text");
  sub->add_option("--trace", args->trace, "firings; matches: also the facts each condition matched; "
                  "actions: only firings with actions; none: only the goal and the end")
      ->check(CLI::IsMember({"firings", "matches", "actions", "none"}))
      ->type_name("WHAT");
  sub->add_flag("--final-facts", args->facts, "print the facts at the end that a rule can change");
  sub->add_flag("--all-facts", args->all_facts, "print every fact at the end, the static ones too (the graphs', constants)");
  sub->add_flag("!--no-loop-check", args->loop_check,
                "chain: run on when the state comes back (else the run stops there, exit 3, naming the loop's rules)");
  sub->add_flag("!--no-sort", args->search.sort, "plan: do not order children");
  sub->add_flag("!--no-cycle", args->search.cycle, "plan: do not prune states already on the path");
  sub->add_flag("!--no-trans", args->search.trans, "plan: no transposition table");
  sub->add_flag("!--no-commute", args->search.commute,
                "plan: search every order of firings at one instant that commute");
  sub->add_flag("--symmetry", args->search.symmetry,
                "plan: one state for the mirror images under a swap of interchangeable constants (and, with --no-commute, skip a child mirroring a sibling)");
  sub->add_option("--tt-mb", args->search.tt_mb, "plan: the transposition table's size in MiB (0: none; default 64)")
      ->check(integer_in(0, kMaxTranspositionMb))
      ->type_name("MB");
  sub->add_flag("--wait", args->search.wait, "plan: also wait for the next event when something is enabled");
  sub->add_option("--match", args->match,
                  "plan: how each node's activations are found: recompute (a native module's joins, afresh at each node, "
                  "over memories kept from the deltas; the default with a module), incremental (kept from the deltas: the "
                  "RETE interpreter, the default without a module, or the module's matches with an undo log), or naive "
                  "(every rule rematched against the whole state)")
      ->check(CLI::IsMember({"recompute", "incremental", "naive"}))
      ->type_name("HOW");
  args->search.threads = std::max(1u, std::thread::hardware_concurrency());
  sub->add_option("--threads", args->search.threads,
                  "plan: threads searching (default: the cores there are; 1: one, the serial search)")
      ->check(integer_in(1, 256))
      ->type_name("N");
  sub->add_option("--max-nodes", args->search.max_nodes, "plan: stop after expanding this many nodes (exit 3)")
      ->check(integer_in(1, UINT64_MAX))
      ->type_name("N");
  sub->add_option("--time-limit", args->search.time_limit, "plan: stop after this many seconds (exit 3)")
      ->check(positive_seconds())
      ->type_name("S");
  sub->add_option("--max-memory", args->search.max_memory_mb, "plan: stop once the process holds this many MiB (exit 6)")
      ->check(integer_in(1, UINT32_MAX))
      ->type_name("MB");
  return {sub, [args, &global, sub] {
            // An option of the other mode would be ignored: refuse it rather than say nothing.
            const bool plan = args->mode == "plan";
            for (const char* name : {"--trace", "--final-facts", "--all-facts", "--max-firings", "--no-loop-check", "--no-sort", "--no-cycle", "--no-trans",
                                     "--no-commute", "--symmetry", "--tt-mb", "--wait", "--match", "--threads", "--max-nodes", "--time-limit",
                                     "--max-memory"}) {
              bool chain_only = std::string_view(name) == "--trace" || std::string_view(name) == "--final-facts" ||
                                std::string_view(name) == "--max-firings" || std::string_view(name) == "--no-loop-check" ||
                                std::string_view(name) == "--all-facts";
              if (sub->get_option(name)->count() > 0 && chain_only == plan) {
                std::cerr << fmt::format("fasc: error: {} applies to --mode {}, not to --mode {}\n", name,
                                         chain_only ? "chain" : "plan", args->mode);
                return kExitUsage;
              }
            }
            int status = kExitOk;
            // A chain run's initial facts leave the rule set, and go once in the working memory.
            std::optional<FactList> init;
            auto rs = load_rule_set_input(args->in, global, status, plan ? nullptr : &init);
            if (!rs) return status;
            if (plan) {
              try {
                return run_plan(*rs, *args);
              } catch (const RunError& e) {
                std::cerr << "fasc: run error: " << e.what() << "\n";
                return kExitRunError;
              }
            }
            Printer out(*rs, *args);
            InterruptScope interrupt;
            try {
              ChainSession session = init ? ChainSession(rs, std::move(*init)) : ChainSession(rs);
              session.set_report_matched(args->trace == "matches");  // the one trace that prints them
              long long firings = 0;
              bool goal = session.goal_holds();
              // A loop: the state (facts, what is pending and when, what is enabled; not the clock)
              // comes back. Brent's check: compared with a checkpoint that moves at powers of two,
              // so it costs a hash a firing and finds a loop within twice its length.
              LoopCheck loops(session);
              if (goal) out.goal(session.time());
              ChainFiring f;  // reused from firing to firing
              while (firings < args->max_firings) {
                if (interrupt.requested()) {
                  out.end(session, "interrupted", firings);
                  return kExitInterrupted;
                }
                if (!session.step(f)) {
                  if (!goal && session.goal_holds()) out.goal(session.time());
                  out.end(session, "quiescent", firings);
                  return kExitOk;
                }
                ++firings;
                out.firing(f);
                if (!goal && session.goal_holds()) out.goal(session.time());
                goal = session.goal_holds();
                if (args->loop_check)
                  if (std::string loop = loops.after(session, f.rule, firings); !loop.empty()) {
                    out.end(session, "loop", firings, loop);
                    return kExitBudget;
                  }
              }
              out.end(session, "max-firings", firings);
              return kExitBudget;
            } catch (const RunError& e) {
              std::cout.flush();
              std::cerr << "fasc: run error: " << e.what() << "\n";
              return kExitRunError;
            }
          }};
}

}  // namespace fas::cli
