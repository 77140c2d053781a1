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

namespace fas::cli {

std::string module_name(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string(), out;
  for (char c : stem) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "rules_" + out;
  return out;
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

std::shared_ptr<const CompiledRules> attach_native(const CompiledRules& rs, int& status) {
  std::string module = build_module(rs, "rules", status);
  if (module.empty()) return nullptr;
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
