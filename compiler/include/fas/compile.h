// The compiler for a host that compiles at run time (fas::compiler): .fas and .aog sources to a
// RuleSet, as `fasc compile` does. Errors: fas::Error of kind Compile, whose message holds every
// diagnostic as fasc prints it (file:line:col: error: ..., the line and a caret).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fas/rule_set.h"

namespace fas {

struct CompileOptions {
  // Where `import "name";` finds modules: the stdlib's directory (installed at
  // PREFIX/share/fasc/stdlib; the CMake package names it fas_STDLIB_DIR).
  std::vector<std::string> import_dirs;
  std::string graph;                   // this .aog in place of the one the rules import
  std::vector<std::string> only_ops;   // the graph's ops the rules may use (all when empty)
  std::vector<std::string> sequence;   // a fixed sequence: ops making one solution tree, in order
  std::size_t max_source_bytes = std::size_t{256} << 20;
  // Join each rule's patterns as written instead of in the order the compiler chooses (the
  // results are the same; docs/language.md, "pre").
  bool written_join_order = false;
};

RuleSet compile_files(const std::vector<std::string>& files, const CompileOptions& options = {});

}  // namespace fas
