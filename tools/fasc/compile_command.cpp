// fasc compile FILE... [--dump=FORM] [-o FILE.fasb] [--emit cpp NAME] [--native -o NAME.so]
// [--emit native DIR]: checks, then prints or writes the forms asked for.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "ast/ast_dump.h"
#include "build_info.h"
#include "command.h"
#include "option_checks.h"
#include "compile_rule_set.h"
#include "detail/network_dump.h"
#include "emit/emit_cpp.h"
#include "native/emit_native.h"
#include "native_rules.h"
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
  std::vector<std::string> emit;  // {"cpp", NAME} or {"native", DIR}
};
}  // namespace

Command add_compile(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CompileArgs>();
  CLI::App* sub = app.add_subcommand("compile", "compile .fas rule files (with their .aog graphs)");
  args->in.add_options(*sub, "the .fas and .aog files (their imports follow)");
  sub->add_option("--dump", args->dump,
                  "print an intermediate form to stdout: ast (as parsed), checked (resolved), "
                  "ir (rules as chains of conditions) or rete (the network)")
      ->check(CLI::IsMember({"ast", "checked", "ir", "rete"}))
      ->type_name("FORM");
  sub->add_option("--dot", args->dot, "write the RETE network for Graphviz to FILE")
      ->check(non_empty_path())
      ->type_name("FILE");
  sub->add_option("-o,--output", args->output, "write the compiled rule set to FILE (.fasb; with --native, the module NAME.so)")
      ->check(non_empty_path())
      ->type_name("FILE");
  sub->add_option("--emit", args->emit,
                  "write the compiled rule set as C++: --emit cpp NAME writes NAME.hpp and NAME.cpp (the tables); "
                  "--emit native DIR writes the native matcher's sources into DIR")
      ->expected(2)
      ->type_name("cpp NAME|native DIR")
      ->check(CLI::Validator(
          [](std::string& s) { return s.empty() ? std::string("an empty name") : std::string(); }, "NAME"));
  return {sub, [args, &global] {
            if (!args->emit.empty() && args->emit[0] != "cpp" && args->emit[0] != "native") {
              std::cerr << fmt::format("fasc: error: --emit {} {}: the forms are cpp (--emit cpp NAME) and native (--emit native DIR)\n",
                                       args->emit[0], args->emit[1]);
              return kExitUsage;
            }
            if (args->in.native && args->output.empty()) {
              std::cerr << "fasc: error: --native writes a module: name it with -o NAME.so\n";
              return kExitUsage;
            }
            if (!args->emit.empty() && args->emit[0] == "cpp") {
              std::string stem = std::filesystem::path(args->emit[1]).filename().string();
              if (stem.empty() || stem == "." || stem == "..") {
                std::cerr << fmt::format("fasc: error: --emit cpp {}: NAME names the files it writes (NAME.hpp, NAME.cpp), "
                                         "not a folder\n", args->emit[1]);
                return kExitUsage;
              }
            }
            auto write = [](const std::string& path, const std::string& text) {
              std::string err = write_file_atomically(path, text);
              if (!err.empty()) std::cerr << "fasc: error: " << err << "\n";
              return err.empty();
            };
            // The module built (or found) into -o.
            auto write_module = [&](const std::string& module) {
              std::ifstream in(module, std::ios::binary);
              std::optional<std::string> bytes;
              if (in) bytes.emplace(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
              if (!bytes || bytes->empty()) {
                std::cerr << fmt::format("fasc: error: cannot read the module built ({})\n", module);
                return kExitNative;
              }
              return write(args->output, *bytes) ? kExitOk : kExitOutput;
            };
            // When the module is all this writes, one built from these inputs as they are now comes
            // from the cache without a front end (native/input_manifest.h).
            bool module_only = args->in.native && args->dump.empty() && args->dot.empty() && args->emit.empty();
            std::optional<std::uint64_t> inputs;
            if (module_only) inputs = native_inputs_key(args->in, global, module_name(args->in.files[0]));
            if (inputs)
              if (std::string module = module_by_inputs(*inputs); !module.empty()) return write_module(module);
            ReadFiles read;
            CompiledInputs c;
            compile_inputs(args->in, global, c, inputs ? &read : nullptr);
            int status = c.status;
            if (!c.fe.checked) return status;  // nothing is printed from a program with errors
            SourceManager& sources = c.sources;
            FrontEnd& fe = c.fe;
            if (args->dump == "ast") std::cout << ast::dump(fe.ast, sources);
            if (args->dump == "checked") std::cout << sema::dump(*fe.checked);
            if (args->dump == "ir") std::cout << ir::dump(ir::lower(*fe.checked, args->in.join()));
            if (args->dump == "rete" || !args->dot.empty() || !args->output.empty() || !args->emit.empty()) {
              CompiledRules rs = compile_rule_set(*fe.checked, args->in.join());
              if (args->dump == "rete") std::cout << dump_network(rs);
              if (!args->dot.empty() && !write(args->dot, network_dot(rs))) return kExitOutput;
              if (!args->output.empty() && !args->in.native && !write(args->output, save_rule_set(rs, artifact_info(sources))))
                return kExitOutput;
              if (args->in.native) {
                int built = kExitOk;
                std::string module = build_module(rs, module_name(args->in.files[0]), built);
                if (module.empty()) return built;
                // Found by these inputs next time, unless they said something (printed again then).
                if (inputs && c.diagnostics == 0) remember_inputs(*inputs, read, module);
                if (int written = write_module(module); written != kExitOk) return written;
              }
              if (!args->emit.empty() && args->emit[0] == "native") {
                std::filesystem::path dir(args->emit[1]);
                std::error_code ec;
                std::filesystem::create_directories(dir, ec);
                if (ec) {
                  std::cerr << fmt::format("fasc: error: cannot make the folder '{}': {}\n", args->emit[1], ec.message());
                  return kExitOutput;
                }
                std::string name = module_name(args->in.files[0]);
                NativeSources code = emit_native(rs, save_rule_set(rs, artifact_info(sources)), name);
                for (const NativeFile& f : code.files)
                  if (!write((dir / f.name).string(), f.text)) return kExitOutput;
              }
              if (!args->emit.empty() && args->emit[0] == "cpp") {
                std::filesystem::path base(args->emit[1]);
                std::string header = base.filename().string() + ".hpp";
                EmittedCpp code = emit_cpp(save_rule_set(rs, artifact_info(sources)),
                                           cpp_identifier(base.filename().string()), header);
                // The source first: a header without its source is the smaller harm.
                if (!write(args->emit[1] + ".cpp", code.source) || !write(args->emit[1] + ".hpp", code.header))
                  return kExitOutput;
              }
            }
            return status;
          }};
}

}  // namespace fas::cli
