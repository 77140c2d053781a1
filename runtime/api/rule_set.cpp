#include "fas/rule_set.h"

#include "detail/artifact.h"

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

std::vector<std::string> RuleSet::rule_names() const {
  std::vector<std::string> out;
  for (const Rule& r : tables_->rules) out.push_back(r.name);
  return out;
}

bool RuleSet::has_goal() const { return tables_->goal.has_value(); }

}  // namespace fas
