// The subcommands of fasc: each file adds one to the app and returns how to run it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "diag/diagnostic.h"
#include "load/load.h"

namespace fas::cli {

// Exit statuses (README): 0 done, 1 errors in the input, 2 a usage error, 3 a budget ended the
// run (--max-firings, --max-nodes, --time-limit), 4 a rule's right-hand side could not be
// computed, 5 the search found no schedule at all (or `fasc replay`'s schedule fails).
inline constexpr int kExitOk = 0;
inline constexpr int kExitInputError = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitBudget = 3;
inline constexpr int kExitRunError = 4;
inline constexpr int kExitNoSchedule = 5;
inline constexpr int kExitMemory = 6;
inline constexpr int kExitOutOfMemory = 7;
inline constexpr int kExitOutput = 8;  // stdout could not be written
inline constexpr int kExitNative = 9;  // a native module could not be built (no C++ compiler, or it failed)
inline constexpr int kExitInterrupted = 130;

struct GlobalOptions {
  std::vector<std::string> stdlib_dirs;  // --stdlib, then FASC_STDLIB, then the built-in ones
  int error_limit = 50;                   // --error-limit: errors printed (0: all)
  std::size_t max_input = std::size_t{256} << 20;  // --max-input: the largest source file
  [[nodiscard]] LoadOptions load_options() const;
};

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

Command add_check(CLI::App& app, const GlobalOptions& global);
Command add_compile(CLI::App& app, const GlobalOptions& global);
Command add_run(CLI::App& app, const GlobalOptions& global);
Command add_graph(CLI::App& app, const GlobalOptions& global);
Command add_simulate(CLI::App& app, const GlobalOptions& global);
Command add_serve(CLI::App& app, const GlobalOptions& global);
Command add_explain(CLI::App& app, const GlobalOptions& global);
Command add_replay(CLI::App& app, const GlobalOptions& global);
Command add_fmt(CLI::App& app, const GlobalOptions& global);

// Prints every diagnostic (and the count) to stderr; returns kExitInputError if any is an error.
int report(const Diagnostics& diags, const SourceManager& sources, const GlobalOptions& global);

}  // namespace fas::cli
