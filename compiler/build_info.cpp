#include "build_info.h"

#include "detail/solution_trees.h"
#include "fas/version.h"

namespace fas {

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

std::string sequence_problem(const sema::Program& program, const std::vector<std::string>& order) {
  std::string why = "no imported graph has these ops";
  for (const andor::Graph& g : program.graphs) {
    why = andor::fixed_sequence_problem(g, order);
    if (why.empty()) break;
  }
  return why;
}

}  // namespace fas
