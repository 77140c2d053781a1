// fasc check FILE...: reports every error and warning in the files and what they import.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.h"
#include "rule_set_input.h"

namespace fas::cli {

namespace {
struct CheckArgs {
  RuleSetInputs in;  // --facts, --graph, --only, --sequence: checked as `fasc run` would take them
};
}  // namespace

Command add_check(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand("check", "check .fas rule files and .aog graphs; write nothing");
  args->in.add_options(*sub, "the .fas and .aog files (their imports follow)");
  return {sub, [args, &global] {
            CompiledInputs c;
            compile_inputs(args->in, global, c);
            int status = c.status;
            const SourceManager& sources = c.sources;
            const FrontEnd& fe = c.fe;
            if (fe.checked) {
              const sema::Program& p = *fe.checked;
              std::cout << fmt::format("ok: {} file{}, {} states, {} initial facts, {} rules, {} graph{}{}\n",
                                       sources.size(), sources.size() == 1 ? "" : "s",
                                       p.shapes.size(), p.init.size(), p.rules.size(),
                                       p.graphs.size(), p.graphs.size() == 1 ? "" : "s",
                                       p.goal ? ", a goal" : "");
            }
            return status;
          }};
}

}  // namespace fas::cli
