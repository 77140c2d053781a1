// What `fasc run` runs: one compiled .fasb file, or source files compiled on the spot. Either
// way the same RuleSet, so both give the same output.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "fas/artifact.h"
#include "fas/rule_set.h"

namespace fas::cli {

// The rule set, or nothing with the errors printed and `status` set.
std::shared_ptr<const RuleSet> load_rule_set_input(const std::vector<std::string>& files,
                                                   const GlobalOptions& global, int& status);

// The version and source hash stamped into a .fasb compiled from `sources`.
ArtifactInfo artifact_info(const SourceManager& sources);

}  // namespace fas::cli
