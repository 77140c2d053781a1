// Many rule sets' native modules in one compiler run (a unity build of their generated sources,
// linked with FASC_NATIVE_LINKED), each rule set then attached to its module: the tests that
// run rule sets through the native back end by the dozen.
#pragma once

#include <dlfcn.h>

#include <algorithm>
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
  std::vector<void*> handles;        // dlopen's, kept open for the process
};

// `rules` (compiled), each given the module generated from it; `prefix` names them (PREFIX1, ...).
// At most kChunk rule sets to a compiler run: the compiler's memory grows with its source (a
// campaign's 600 sets in one took 4 GB and 9 minutes before they were split), and the suite's
// batches are one run each.
inline NativeBatch build_native_batch(std::vector<CompiledRules> rules, const std::string& prefix) {
  constexpr std::size_t kChunk = 100;
  NativeBatch b;
  for (std::size_t first = 0; first < rules.size(); first += kChunk) {
    const std::size_t end = std::min(rules.size(), first + kChunk);
    NativeSources all;
    all.main = "all.cpp";
    all.files.push_back({"all.cpp", ""});
    std::string unity = "#define FASC_NATIVE_LINKED 1\n";
    for (std::size_t i = first; i < end; ++i) {
      std::string name = fmt::format("{}{}", prefix, i + 1);
      NativeSources one = emit_native(rules[i], save_rule_set(rules[i], {}), name);
      for (auto& f : one.files) {
        bool support = f.name != one.main;
        if (support && i > first) continue;
        all.files.push_back(std::move(f));
      }
      unity += fmt::format("#include \"{}.cpp\"\n", name);
    }
    all.files[0].text = unity;
    NativeBuild built = build_native(all, "-O1");
    REQUIRE_MESSAGE(built.error.empty(), built.error);
    void* handle = dlopen(built.module.c_str(), RTLD_NOW | RTLD_LOCAL);
    REQUIRE_MESSAGE(handle, dlerror());
    b.handles.push_back(handle);
    for (std::size_t i = first; i < end; ++i) {
      std::string name = fmt::format("{}{}", prefix, i + 1);
      auto entry = reinterpret_cast<fasc_native_entry>(dlsym(handle, fmt::format("{}_native", name).c_str()));
      REQUIRE(static_cast<bool>(entry));
      auto module = NativeModule::linked(entry(), name);
      module->check(rules[i]);
      rules[i].native = module;
    }
  }
  b.rules = std::move(rules);
  return b;
}

}  // namespace fas::test
