// Instance facts for a compiled rule set (issue 16): `fasc run RULES.fasb --facts F` reads .fas
// files of init blocks at run time and checks them against the rule set's declared states with
// the diagnostics a source compilation gives, so that a rule set is compiled once and fed many
// instances (arrival orders, products in stock).
#pragma once

#include <optional>
#include <span>
#include <string>

#include "detail/compiled_rules.h"
#include "diag/diagnostic.h"
#include "load/load.h"

namespace fas {

// `rules` with the facts of `files` after its own initial facts (as a source compilation with
// `--facts` orders them), their new symbols interned in its table. Nothing, with the errors in
// `diags`, when a file cannot be read or parsed, holds more than init blocks, or has a fact that
// no declared state admits.
std::optional<CompiledRules> with_instance_facts(const CompiledRules& rules, std::span<const std::string> files,
                                                 const LoadOptions& options, SourceManager& sources, Diagnostics& diags);

}  // namespace fas
