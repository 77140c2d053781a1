#include "fas/compile.h"

#include <fmt/format.h>

#include "build_info.h"
#include "compile_rule_set.h"
#include "diag/render.h"
#include "fas/error.h"
#include "front_end.h"

namespace fas {

RuleSet compile_files(const std::vector<std::string>& files, const CompileOptions& options) {
  LoadOptions lo;
  lo.stdlib_dirs = options.import_dirs;
  lo.graph_override = options.graph;
  lo.only_ops = options.sequence.empty() ? options.only_ops : options.sequence;
  lo.max_source_bytes = options.max_source_bytes;
  SourceManager sources;
  Diagnostics diags;
  FrontEnd fe = run_front_end(files, lo, sources, diags);
  if (diags.has_errors() || !fe.checked) throw Error(ErrorKind::Compile, render_all(diags, sources));
  if (!options.sequence.empty())
    if (std::string why = sequence_problem(*fe.checked, options.sequence); !why.empty())
      throw Error(ErrorKind::Compile, fmt::format("the sequence is not an assembly sequence: {}", why));
  fe.ast = {};
  ArtifactInfo info = artifact_info(sources);
  return RuleSet(std::make_shared<const CompiledRules>(compile_rule_set(*fe.checked, options.written_join_order ? ir::JoinOrder::Written : ir::JoinOrder::Optimised)), info.compiler_version,
                 info.source_hash);
}

}  // namespace fas
