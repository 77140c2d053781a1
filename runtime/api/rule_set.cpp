#include "fas/rule_set.h"

#include "detail/artifact.h"
#include "native/native_module.h"

namespace fas {

RuleSet::RuleSet(std::shared_ptr<const CompiledRules> tables, std::string compiler_version, std::uint64_t source_hash)
    : tables_(std::move(tables)), compiler_version_(std::move(compiler_version)), source_hash_(source_hash) {}

RuleSet RuleSet::load_file(const std::string& path) {
  ArtifactInfo info;
  try {
    auto rs = std::make_shared<const CompiledRules>(load_rule_set_file(path, &info));
    return RuleSet(std::move(rs), info.compiler_version, info.source_hash);
  } catch (const ArtifactError& e) {
    throw Error(ErrorKind::Load, path + ": " + e.what());
  }
}

RuleSet RuleSet::load_memory(std::string_view bytes) {
  ArtifactInfo info;
  auto rs = std::make_shared<const CompiledRules>(load_rule_set(bytes, &info));
  return RuleSet(std::move(rs), info.compiler_version, info.source_hash);
}

namespace {

RuleSet from_module(const std::shared_ptr<const NativeModule>& m) {
  std::string_view bytes(reinterpret_cast<const char*>(m->api().fasb), m->api().fasb_size);
  ArtifactInfo info;
  try {
    auto rs = load_rule_set(bytes, &info);
    return RuleSet(fas::with_native(std::move(rs), m), info.compiler_version, info.source_hash);
  } catch (const ArtifactError& e) {
    throw Error(ErrorKind::Load, m->where() + ": its rule set: " + e.what());
  }
}

}  // namespace

RuleSet RuleSet::load_native(const std::string& path) {
  try {
    return from_module(NativeModule::load(path));
  } catch (const Error& e) {
    if (std::string_view(e.what()).starts_with(path + ": ")) throw;
    throw Error(ErrorKind::Load, path + ": " + e.what());
  }
}

RuleSet RuleSet::from_native(const fasc_native_module* module) {
  std::string where = module && module->name ? std::string("native module ") + module->name : "native module";
  try {
    return from_module(NativeModule::linked(module, where));
  } catch (const Error& e) {
    if (std::string_view(e.what()).starts_with(where + ": ")) throw;
    throw Error(ErrorKind::Load, where + ": " + e.what());
  }
}

RuleSet RuleSet::with_native(const std::string& module_path) const {
  try {
    CompiledRules copy = *tables_;
    return RuleSet(fas::with_native(std::move(copy), NativeModule::load(module_path)), compiler_version_, source_hash_);
  } catch (const Error& e) {
    throw Error(ErrorKind::Load, module_path + ": " + e.what());
  }
}

bool RuleSet::native() const { return tables_->native != nullptr; }

std::vector<std::string> RuleSet::rule_names() const {
  std::vector<std::string> out;
  for (const Rule& r : tables_->rules) out.push_back(r.name);
  return out;
}

bool RuleSet::has_goal() const { return tables_->goal.has_value(); }

}  // namespace fas
