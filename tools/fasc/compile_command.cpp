// fasc compile FILE... [--dump=ast|checked]: checks, then prints the form asked for.
#include <iostream>
#include <memory>

#include "ast/ast_dump.h"
#include "command.h"
#include "option_checks.h"
#include "compile_rule_set.h"
#include "fas/network_dump.h"
#include "front_end.h"
#include "ir/lower.h"
#include "output_file.h"
#include "rule_set_input.h"
#include "sema/checked_dump.h"

namespace fas::cli {

namespace {
struct CompileArgs {
  RuleSetInputs in;
  std::string dump;
  std::string dot;
  std::string output;
};
}  // namespace

Command add_compile(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CompileArgs>();
  CLI::App* sub = app.add_subcommand("compile", "compile .fas rule files (with their .aog graphs)");
  sub->add_option("files", args->in.files, "the .fas and .aog files (their imports follow)")
      ->required()
      ->type_name("FILE");
  args->in.add_options(*sub);
  sub->add_option("--dump", args->dump,
                  "print an intermediate form to stdout: ast (as parsed), checked (resolved), "
                  "ir (rules as chains of conditions) or rete (the network)")
      ->check(CLI::IsMember({"ast", "checked", "ir", "rete"}))
      ->type_name("FORM");
  sub->add_option("--dot", args->dot, "write the RETE network for Graphviz to FILE")
      ->check(non_empty_path())
      ->type_name("FILE");
  sub->add_option("-o,--output", args->output, "write the compiled rule set to FILE (.fasb)")
      ->check(non_empty_path())
      ->type_name("FILE");
  return {sub, [args, &global] {
            CompiledInputs c;
            compile_inputs(args->in, global, c);
            int status = c.status;
            if (!c.fe.checked) return status;  // nothing is printed from a program with errors
            SourceManager& sources = c.sources;
            FrontEnd& fe = c.fe;
            if (args->dump == "ast") std::cout << ast::dump(fe.ast, sources);
            if (args->dump == "checked") std::cout << sema::dump(*fe.checked);
            if (args->dump == "ir") std::cout << ir::dump(ir::lower(*fe.checked));
            if (args->dump == "rete" || !args->dot.empty() || !args->output.empty()) {
              RuleSet rs = compile_rule_set(*fe.checked);
              if (args->dump == "rete") std::cout << dump_network(rs);
              auto write = [](const std::string& path, const std::string& text) {
                std::string err = write_file_atomically(path, text);
                if (!err.empty()) std::cerr << "fasc: error: " << err << "\n";
                return err.empty();
              };
              if (!args->dot.empty() && !write(args->dot, network_dot(rs))) return kExitOutput;
              if (!args->output.empty() && !write(args->output, save_rule_set(rs, artifact_info(sources))))
                return kExitOutput;
            }
            return status;
          }};
}

}  // namespace fas::cli
