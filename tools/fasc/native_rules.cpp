#include "native_rules.h"

#include <cctype>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "command.h"
#include "detail/artifact.h"
#include "fas/version.h"
#include "native/build_native.h"
#include "native/native_module.h"
#include "output_file.h"

namespace fas::cli {

std::string module_name(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string(), out;
  for (char c : stem) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "rules_" + out;
  return out;
}

std::optional<std::uint64_t> native_inputs_key(const RuleSetInputs& in, const GlobalOptions& global, const std::string& name) {
  // Sources only: a compiled rule set's file is not read by the loader, so no manifest would
  // know it changed.
  for (const std::string& f : in.files)
    if (f.ends_with(".fasb") || f.ends_with(".so")) return std::nullopt;
  std::string error;
  std::vector<std::string> command = native_compile_command(error);
  if (command.empty() || native_cache_dir().empty()) return std::nullopt;
  std::vector<std::string> parts = {name, "files"};
  parts.insert(parts.end(), in.files.begin(), in.files.end());
  parts.push_back("facts");
  parts.insert(parts.end(), in.facts.begin(), in.facts.end());
  for (const std::string* o : {&in.graph, &in.only, &in.sequence, &in.join_order}) parts.push_back(*o);
  // Where stdlib modules are looked for, $FASC_STDLIB and the built-in folders included.
  parts.push_back("stdlib");
  for (const std::string& d : global.load_options().stdlib_dirs) parts.push_back(d);
  parts.push_back(std::to_string(global.max_input));
  // The build's command, and its compiler's size and time (a new one may make another module).
  std::error_code ec;
  parts.insert(parts.end(), command.begin(), command.end());
  parts.push_back(std::to_string(std::filesystem::file_size(command[0], ec)));
  parts.push_back(std::to_string(std::filesystem::last_write_time(command[0], ec).time_since_epoch().count()));
  return inputs_key(parts);
}

std::string module_by_inputs(std::uint64_t key) { return module_for_inputs(native_cache_dir(), key).value_or(""); }

void remember_inputs(std::uint64_t key, const ReadFiles& read, const std::string& module) {
  // A manifest that cannot be written is left out: the next build compiles again.
  if (std::string text = manifest_text(read, module); !text.empty())
    (void)write_file_atomically(manifest_path(native_cache_dir(), key), text);
}

std::string build_module(const CompiledRules& rs, const std::string& name, int& status) {
  std::string fasb = save_rule_set(rs, ArtifactInfo{kFasbVersion, kVersion, 0});
  NativeBuild b = build_native(emit_native(rs, fasb, name));
  if (!b.error.empty()) {
    std::cerr << fmt::format("fasc: error: --native: {}\n", b.error);
    status = kExitNative;
    return "";
  }
  return b.module;
}

std::shared_ptr<const CompiledRules> attach_native(const CompiledRules& rs, int& status, std::string* built) {
  std::string module = build_module(rs, kRunModule, status);
  if (module.empty()) return nullptr;
  if (built) *built = module;
  try {
    return with_native(rs, NativeModule::load(module));
  } catch (const Error& e) {
    std::cerr << fmt::format("fasc: error: --native: the module built ({}): {}\n", module, e.what());
    status = kExitNative;
    return nullptr;
  }
}

std::shared_ptr<const CompiledRules> load_module_file(const std::string& path, int& status) {
  try {
    return NativeModule::load(path)->rules();
  } catch (const Error& e) {
    std::cerr << fmt::format("{}: error: {}\n", path, e.what());
    status = kExitInputError;
    return nullptr;
  }
}

}  // namespace fas::cli
