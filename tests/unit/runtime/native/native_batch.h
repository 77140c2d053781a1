// Many rule sets' native modules in one compiler run (a unity build of their generated sources,
// linked with FASC_NATIVE_LINKED), each rule set then attached to its module: the tests that
// run rule sets through the native back end by the dozen.
#pragma once

#include <dlfcn.h>

#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <fmt/format.h>

#include "detail/artifact.h"
#include "detail/compiled_rules.h"
#include "native/build_native.h"
#include "native/emit_native.h"
#include "native/native_module.h"

namespace fas::test {

struct NativeBatch {
  std::vector<CompiledRules> rules;  // each with its module attached
  void* handle = nullptr;            // dlopen's, kept open for the process
};

// `rules` (compiled), each given the module generated from it; `prefix` names them (PREFIX1, ...).
inline NativeBatch build_native_batch(std::vector<CompiledRules> rules, const std::string& prefix) {
  NativeBatch b;
  NativeSources all;
  all.main = "all.cpp";
  all.files.push_back({"all.cpp", ""});
  std::string unity = "#define FASC_NATIVE_LINKED 1\n";
  for (std::size_t i = 0; i < rules.size(); ++i) {
    std::string name = fmt::format("{}{}", prefix, i + 1);
    NativeSources one = emit_native(rules[i], save_rule_set(rules[i], {}), name);
    for (auto& f : one.files) {
      bool support = f.name != one.main;
      if (support && i > 0) continue;
      all.files.push_back(std::move(f));
    }
    unity += fmt::format("#include \"{}.cpp\"\n", name);
  }
  all.files[0].text = unity;
  NativeBuild built = build_native(all, "-O1");
  REQUIRE_MESSAGE(built.error.empty(), built.error);
  b.handle = dlopen(built.module.c_str(), RTLD_NOW | RTLD_LOCAL);
  REQUIRE_MESSAGE(b.handle, dlerror());
  for (std::size_t i = 0; i < rules.size(); ++i) {
    std::string name = fmt::format("{}{}", prefix, i + 1);
    auto entry = reinterpret_cast<fasc_native_entry>(dlsym(b.handle, fmt::format("{}_native", name).c_str()));
    REQUIRE(static_cast<bool>(entry));
    auto module = NativeModule::linked(entry(), name);
    module->check(rules[i]);
    rules[i].native = module;
  }
  b.rules = std::move(rules);
  return b;
}

}  // namespace fas::test
