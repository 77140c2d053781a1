// Checks a loaded rule set's references: every id in range, every slot on a level that has a
// fact with that field, node links consistent, expressions acyclic and shallow. Throws
// ArtifactError on the first problem.
#pragma once

#include "detail/artifact.h"

namespace fas::artifact {

void validate(const CompiledRules& rs);

}  // namespace fas::artifact
