// A schedule file, as `fasc replay` and `fasc explain --schedule` read it: the JSON `fasc run
// --json` writes (`{"schedule": [...]}`), or a list of steps, each {"time", "rule", "actions"?}
// or [time, rule, action?].
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "detail/compiled_rules.h"
#include "engine/replay.h"

namespace fas::cli {

struct ParsedStep {
  ReplayStep step;
  std::optional<Time> duration;  // what the schedule says, to compare
};

// The steps of `path`, their symbols interned in `symbols` (a copy of the rule set's, so that a
// schedule's unknown symbols match nothing). Nothing, with the error printed (file:line:col for
// JSON that does not parse, "step K" for a step that is not one) and `status` set.
std::optional<std::vector<ParsedStep>> read_schedule(const std::string& path, const CompiledRules& rs, SymbolTable& symbols,
                                                     const GlobalOptions& global, int& status);

}  // namespace fas::cli
