#include "front_end.h"

#include "sema/check.h"

namespace fas {

FrontEnd run_front_end(std::span<const std::string> inputs, const LoadOptions& options,
                       SourceManager& sources, Diagnostics& diags) {
  FrontEnd out;
  out.ast = load(inputs, options, sources, diags);
  if (diags.has_errors()) return out;
  out.checked = sema::check(out.ast, sources, diags, options.only_ops);
  return out;
}

}  // namespace fas
