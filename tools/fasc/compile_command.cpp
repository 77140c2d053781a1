// fasc compile FILE... [--dump=ast|checked]: checks, then prints the form asked for.
#include <iostream>
#include <memory>

#include "ast/ast_dump.h"
#include "command.h"
#include "front_end.h"
#include "sema/checked_dump.h"

namespace fas::cli {

namespace {
struct CompileArgs {
  std::vector<std::string> files;
  std::string dump;
};
}  // namespace

Command add_compile(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CompileArgs>();
  CLI::App* sub = app.add_subcommand("compile", "compile .fas rule files (with their .aog graphs)");
  sub->add_option("files", args->files, "the .fas and .aog files (their imports follow)")
      ->required()
      ->type_name("FILE");
  sub->add_option("--dump", args->dump,
                  "print an intermediate form to stdout: ast (as parsed) or checked (resolved)")
      ->check(CLI::IsMember({"ast", "checked"}))
      ->type_name("FORM");
  return {sub, [args, &global] {
            SourceManager sources;
            Diagnostics diags;
            FrontEnd fe = run_front_end(args->files, global.load_options(), sources, diags);
            int status = report(diags, sources);
            if (status != kExitOk) return status;  // nothing is printed from a program with errors
            if (args->dump == "ast") std::cout << ast::dump(fe.ast, sources);
            if (args->dump == "checked") std::cout << sema::dump(*fe.checked);
            return status;
          }};
}

}  // namespace fas::cli
