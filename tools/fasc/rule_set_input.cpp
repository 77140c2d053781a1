#include "rule_set_input.h"

#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "compile_rule_set.h"
#include "fas/version.h"
#include "front_end.h"

namespace fas::cli {

ArtifactInfo artifact_info(const SourceManager& sources) {
  ArtifactInfo info;
  info.compiler_version = std::string("fasc ") + kVersion;
  std::uint64_t h = fnv1a("");
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const SourceFile& f = sources.get(SourceId::from_index(i));
    h = fnv1a(f.text, fnv1a(f.path + '\0', h));
  }
  info.source_hash = h;
  return info;
}

std::shared_ptr<const RuleSet> load_rule_set_input(const std::vector<std::string>& files,
                                                   const GlobalOptions& global, int& status) {
  if (files.size() == 1 && files[0].ends_with(".fasb")) {
    std::ifstream in(files[0], std::ios::binary);
    std::ostringstream bytes;
    if (in) bytes << in.rdbuf();
    if (!in) {
      std::cerr << fmt::format("{}: error: cannot read this file\n", files[0]);
      status = kExitInputError;
      return nullptr;
    }
    try {
      return std::make_shared<const RuleSet>(load_rule_set(bytes.str()));
    } catch (const ArtifactError& e) {
      std::cerr << fmt::format("{}: error: {}\n", files[0], e.what());
      status = kExitInputError;
      return nullptr;
    }
  }
  for (const std::string& f : files)
    if (f.ends_with(".fasb")) {
      std::cerr << fmt::format("{}: error: a compiled rule set runs alone, not with other files\n", f);
      status = kExitUsage;
      return nullptr;
    }
  SourceManager sources;
  Diagnostics diags;
  FrontEnd fe = run_front_end(files, global.load_options(), sources, diags);
  status = report(diags, sources);
  if (status != kExitOk) return nullptr;
  return std::make_shared<const RuleSet>(compile_rule_set(*fe.checked));
}

}  // namespace fas::cli
