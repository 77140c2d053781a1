// The native back end on the command line: a rule set's module built (through the cache) and
// attached, or a module file loaded (docs/native.md).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "detail/compiled_rules.h"
#include "native/input_manifest.h"
#include "rule_set_input.h"

namespace fas::cli {

// The module of `rs` (named `name`, a C identifier), built or found in the cache: its file, or
// empty with the error printed and `status` set (kExitNative).
std::string build_module(const CompiledRules& rs, const std::string& name, int& status);
// The name of the modules attach_native builds.
inline constexpr const char* kRunModule = "rules";
// `rs` with its native module attached (built or found in the cache; its file into `module` when
// given), or nothing with the error printed and `status` set.
std::shared_ptr<const CompiledRules> attach_native(const CompiledRules& rs, int& status, std::string* module = nullptr);
// The rule set a module file (NAME.so) carries, its module attached; nothing with the error
// printed and `status` set (kExitInputError).
std::shared_ptr<const CompiledRules> load_module_file(const std::string& path, int& status);
// A C identifier made from a file's stem ("pump-gearbox" -> "pump_gearbox").
std::string module_name(const std::string& path);

// A module found by its inputs, the front end skipped (native/input_manifest.h): the key of the
// sources of `in` as given, with the options that change what they compile to, the module's name
// and the C++ compiler (nothing: not sources, no cache, or no compiler, which the build reports); the
// module they made, from the cache (empty: none, or the files have changed); and the record of a
// build.
std::optional<std::uint64_t> native_inputs_key(const RuleSetInputs& in, const GlobalOptions& global, const std::string& name);
std::string module_by_inputs(std::uint64_t key);
void remember_inputs(std::uint64_t key, const ReadFiles& read, const std::string& module);

}  // namespace fas::cli
