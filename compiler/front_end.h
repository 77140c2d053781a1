// The compiler's front end as one call: load (read, parse, follow imports), then check.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "ast/ast.h"
#include "diag/diagnostic.h"
#include "load/load.h"
#include "sema/checked.h"

namespace fas {

struct FrontEnd {
  ast::Program ast;
  std::optional<sema::Program> checked;  // absent when any error was reported
};

// Checking stops after loading when a file could not be read or parsed: a partial tree would
// only give misleading follow-on errors.
FrontEnd run_front_end(std::span<const std::string> inputs, const LoadOptions& options,
                       SourceManager& sources, Diagnostics& diags);

}  // namespace fas
