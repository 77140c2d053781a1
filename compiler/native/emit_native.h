// The native back end's generator: C++ specialised to one rule set's network (docs/native.md).
// Per alpha memory its constant tests as code; per rule and per condition a fact can arrive at,
// the join from that fact outwards as nested loops, in an order chosen for that condition and
// probing hash indexes chosen at generation time; `not`s and tests inlined; the module's entry
// point with the rule set's .fasb bytes and the hashes the runtime checks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "detail/compiled_rules.h"

namespace fas {

struct NativeFile {
  std::string name;  // relative to the folder the sources go in
  std::string text;
};

struct NativeSources {
  std::vector<NativeFile> files;  // the generated source first, then the support headers
  std::string main;               // the generated source's name
};

// `fasb`: the rule set as a .fasb file's bytes (the module carries it); `name`: a C identifier
// for the module (the source is NAME.cpp, and the host of linked sources calls NAME_native()).
NativeSources emit_native(const CompiledRules& rs, std::string_view fasb, const std::string& name);

}  // namespace fas
