// The native back end on the command line: a rule set's module built (through the cache) and
// attached, or a module file loaded (docs/native.md).
#pragma once

#include <memory>
#include <string>

#include "detail/compiled_rules.h"

namespace fas::cli {

// The module of `rs` (named `name`, a C identifier), built or found in the cache: its file, or
// empty with the error printed and `status` set (kExitNative).
std::string build_module(const CompiledRules& rs, const std::string& name, int& status);
// `rs` with its native module attached (built or found in the cache), or nothing with the error
// printed and `status` set.
std::shared_ptr<const CompiledRules> attach_native(const CompiledRules& rs, int& status);
// The rule set a module file (NAME.so) carries, its module attached; nothing with the error
// printed and `status` set (kExitInputError).
std::shared_ptr<const CompiledRules> load_module_file(const std::string& path, int& status);
// A C identifier made from a file's stem ("pump-gearbox" -> "pump_gearbox").
std::string module_name(const std::string& path);

}  // namespace fas::cli
