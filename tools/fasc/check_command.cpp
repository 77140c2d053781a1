// fasc check FILE...: reports every error and warning in the files and what they import.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.h"
#include "compile_rule_set.h"
#include "native_rules.h"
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
            if (!fe.checked) return status;
            const sema::Program& p = *fe.checked;
            // --native: the rule set's module is generated and compiled too (into the cache,
            // docs/native.md), so that a rule set the C++ compiler refuses is found here.
            std::string native;
            if (args->in.native) {
              int build_status = kExitOk;
              if (!attach_native(compile_rule_set(p, args->in.join()), build_status)) return build_status;
              native = ", its native module built";
            }
            std::cout << fmt::format("ok: {} file{}, {} states, {} initial facts, {} rules, {} graph{}{}{}\n",
                                     sources.size(), sources.size() == 1 ? "" : "s",
                                     p.shapes.size(), p.init.size(), p.rules.size(),
                                     p.graphs.size(), p.graphs.size() == 1 ? "" : "s",
                                     p.goal ? ", a goal" : "", native);
            return status;
          }};
}

}  // namespace fas::cli
