#include "rule_set_input.h"

#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "build_info.h"
#include "compile_rule_set.h"
#include "front_end.h"
#include "instance_facts.h"
#include "native_rules.h"

namespace fas::cli {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s + ",") {
    if (c == ',' || c == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

void RuleSetInputs::add_options(CLI::App& sub, const char* files_help) {
  sub.add_option("files", files, files_help)->required()->type_name("FILE");
  sub.add_option("--facts", facts, "a .fas of init facts joined to the rule file's (repeatable)")->type_name("FILE");
  sub.add_option("--graph", graph, "this .aog in place of the graph the rule file imports")
      ->check(CLI::Validator([](std::string& s) { return s.ends_with(".aog") ? std::string() : "'" + s + "' is not an .aog graph file"; },
                             "FILE.aog"))
      ->type_name("FILE");
  auto* o = sub.add_option("--only", only, "the graph's ops the rules may use, e.g. a precedence diagram's")
                ->type_name("OPS");
  sub.add_option("--sequence", sequence, "a fixed sequence: ops that make one solution tree, in order")
      ->type_name("OPS")
      ->excludes(o);
  sub.add_option("--join-order", join_order,
                 "optimised (default: the compiler orders each rule's joins) or written (as the rule file has them)")
      ->check(CLI::IsMember({"optimised", "written"}))
      ->type_name("HOW");
  sub.add_flag("--native", native,
               "match through the rule set compiled to C++ (built with the system's C++ compiler, then cached; docs/native.md)");
}

void compile_inputs(const RuleSetInputs& in, const GlobalOptions& global, CompiledInputs& out, ReadFiles* read) {
  LoadOptions options = global.load_options();
  options.read = read;
  options.graph_override = in.graph;
  options.only_ops = split_list(in.sequence.empty() ? in.only : in.sequence);
  options.facts_inputs = in.facts.size();
  std::vector<std::string> files = in.files;
  files.insert(files.end(), in.facts.begin(), in.facts.end());
  Diagnostics diags;
  out.fe = run_front_end(files, options, out.sources, diags);
  FrontEnd& fe = out.fe;
  out.status = report(diags, out.sources, global);
  out.diagnostics = diags.all().size();
  if (out.status != kExitOk) return;
  if (!in.sequence.empty()) {
    if (std::string why = sequence_problem(*fe.checked, split_list(in.sequence)); !why.empty()) {
      std::cerr << fmt::format("fasc: error: --sequence {} is not an assembly sequence: {}\n", in.sequence, why);
      out.status = kExitInputError;
      fe.checked.reset();
    }
  }
}

std::optional<std::string> read_input_file(const std::string& path, const GlobalOptions& global) {
  std::uintmax_t too_large = 0;
  std::optional<std::string> text = read_file(path, global.max_input, too_large);
  if (!text)
    std::cerr << fmt::format("{}: error: {}\n", path,
                             too_large ? fmt::format("{} bytes: more than --max-input", too_large) : "cannot read this file");
  return text;
}

namespace {

// The inputs name one native module, which is the rule set compiled already.
bool one_module(const RuleSetInputs& in) { return in.files.size() == 1 && in.files[0].ends_with(".so"); }

// A rule set made here, its initial facts moved into *init when wanted.
std::shared_ptr<const CompiledRules> made(CompiledRules rs, std::optional<FactList>* init) {
  if (init) *init = std::exchange(rs.init, FactList());
  return std::make_shared<const CompiledRules>(std::move(rs));
}

// (`read`, `said`: what the front end read and how many diagnostics it printed, when it ran.)
std::shared_ptr<const CompiledRules> load_rules(const RuleSetInputs& in, const GlobalOptions& global, int& status,
                                                std::optional<FactList>* init, ReadFiles* read, std::size_t& said) {
  const auto& files = in.files;
  bool module = one_module(in);
  if (module || (files.size() == 1 && files[0].ends_with(".fasb"))) {
    if (!in.graph.empty() || !in.only.empty() || !in.sequence.empty() || in.join_order != "optimised") {
      std::cerr << fmt::format("fasc: error: --graph, --only, --sequence and --join-order apply to sources; a {} is compiled already\n",
                               module ? "native module" : ".fasb");
      status = kExitUsage;
      return nullptr;
    }
    std::shared_ptr<const CompiledRules> rules;
    if (module) {
      rules = load_module_file(files[0], status);
      if (!rules) return nullptr;
    } else {
      try {
        rules = std::make_shared<const CompiledRules>(load_rule_set_file(files[0]));
      } catch (const ArtifactError& e) {
        std::cerr << fmt::format("{}: error: {}\n", files[0], e.what());
        status = kExitInputError;
        return nullptr;
      }
    }
    if (in.facts.empty()) return rules;
    // Instance facts, checked against the compiled rule set's states as a compilation would.
    SourceManager sources;
    Diagnostics diags;
    auto with = with_instance_facts(*rules, in.facts, global.load_options(), sources, diags);
    status = report(diags, sources, global);
    if (!with) return nullptr;
    return made(std::move(*with), init);
  }
  for (const std::string& f : files)
    if (f.ends_with(".fasb") || f.ends_with(".so")) {
      std::cerr << fmt::format("{}: error: a compiled rule set runs alone, not with other files\n", f);
      status = kExitUsage;
      return nullptr;
    }
  CompiledInputs c;
  compile_inputs(in, global, c, read);
  status = c.status;
  said = c.diagnostics;
  if (!c.fe.checked) return nullptr;
  // The syntax tree is done with once checked; a data file's tree is the largest thing held.
  c.fe.ast = {};
  return made(compile_rule_set(*c.fe.checked, in.join()), init);
}

}  // namespace

std::shared_ptr<const CompiledRules> load_rule_set_input(const RuleSetInputs& in, const GlobalOptions& global, int& status,
                                                         std::optional<FactList>* init) {
  // A module is built from the whole rule set, its initial facts included (its hash covers them).
  bool build = in.native && !one_module(in);
  // A module built from these sources as they are now is the rule set, the front end skipped
  // (native/input_manifest.h; the module carries its rule set, as `fasc run NAME.so` runs it).
  std::optional<std::uint64_t> inputs;
  if (build) inputs = native_inputs_key(in, global, kRunModule);
  if (inputs)
    if (std::string module = module_by_inputs(*inputs); !module.empty()) return load_module_file(module, status);
  ReadFiles read;
  std::size_t said = 0;
  auto rules = load_rules(in, global, status, build ? nullptr : init, inputs ? &read : nullptr, said);
  if (!rules || !in.native || rules->native) return rules;
  int build_status = kExitOk;
  std::string module;
  auto native = attach_native(*rules, build_status, &module);
  if (!native) status = build_status;
  else if (inputs && said == 0) remember_inputs(*inputs, read, module);
  return native;
}

}  // namespace fas::cli
