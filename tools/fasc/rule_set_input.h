// What `fasc run` runs: one compiled .fasb file, a native module (NAME.so, which carries its
// rule set), or source files compiled on the spot. Either way the same CompiledRules, so all
// give the same output; --native attaches the rule set's native module (built, or cached).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "detail/artifact.h"
#include "detail/compiled_rules.h"
#include "front_end.h"
#include "ir/join_order.h"
#include "native/input_manifest.h"

namespace fas::cli {

// What a rule set is made of, on the command line: the files, extra facts (`--facts`: a .fas
// holding init blocks, joined to the rule file's), a graph in place of the imported one
// (`--graph`), and a restriction of its ops (`--only`, or `--sequence`: ops that make one
// solution tree, in an order it allows).
struct RuleSetInputs {
  std::vector<std::string> files;
  std::vector<std::string> facts;
  std::string graph;
  std::string only;
  std::string sequence;
  std::string join_order = "optimised";  // --join-order: optimised or written (sources only)
  bool native = false;                   // --native: match through the rule set's generated C++
  [[nodiscard]] ir::JoinOrder join() const {
    return join_order == "written" ? ir::JoinOrder::Written : ir::JoinOrder::Optimised;
  }

  // The files (a positional list, required, described by `files_help`) and the options above.
  void add_options(CLI::App& sub, const char* files_help);
};

// The rule set, or nothing with the errors printed and `status` set. With `init`, a rule set
// made for this load (of sources, or with --facts) has its initial facts moved out into *init,
// so that a caller can let them go once they are in a working memory (a chain run of a data file:
// its facts held twice otherwise); a rule set loaded as it is (a module or .fasb alone, shared
// with the module that holds it) keeps them, and *init stays empty.
std::shared_ptr<const CompiledRules> load_rule_set_input(const RuleSetInputs& in, const GlobalOptions& global, int& status,
                                                         std::optional<FactList>* init = nullptr);

// Compiles the sources of `in` (not a .fasb): the front end's result, diagnostics printed (and
// counted). With `read`, the files the front end read and looked for go there.
struct CompiledInputs {
  SourceManager sources;
  FrontEnd fe;  // fe.checked is empty when status is not kExitOk
  int status = 0;
  std::size_t diagnostics = 0;  // printed (warnings too)
};
void compile_inputs(const RuleSetInputs& in, const GlobalOptions& global, CompiledInputs& out, ReadFiles* read = nullptr);

// A file fasc reads besides the rule set (a schedule, a file to format): its bytes, or nothing
// with `PATH: error: cannot read this file` (or its size past --max-input) printed.
std::optional<std::string> read_input_file(const std::string& path, const GlobalOptions& global);

// "a,b c" -> {a, b, c}
std::vector<std::string> split_list(const std::string& s);

}  // namespace fas::cli
