// fasc check FILE...: reports every error and warning in the files and what they import.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.h"
#include "front_end.h"

namespace fas::cli {

namespace {
struct CheckArgs {
  std::vector<std::string> files;
};
}  // namespace

Command add_check(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand("check", "check .fas rule files and .aog graphs; write nothing");
  sub->add_option("files", args->files, "the .fas and .aog files (their imports follow)")
      ->required()
      ->type_name("FILE");
  return {sub, [args, &global] {
            SourceManager sources;
            Diagnostics diags;
            FrontEnd fe = run_front_end(args->files, global.load_options(), sources, diags);
            int status = report(diags, sources, global);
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
