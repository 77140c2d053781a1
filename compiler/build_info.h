// What `fasc compile` and a host compiling at run time share beyond the front end: the stamp a
// .fasb carries and the check of a fixed sequence.
#pragma once

#include <string>
#include <vector>

#include "detail/artifact.h"
#include "sema/checked.h"
#include "source/source_manager.h"

namespace fas {

// The compiler's version and the hash of the sources (paths and texts, in load order).
ArtifactInfo artifact_info(const SourceManager& sources);

// Empty, or why `order` is not an assembly sequence of any graph the program imports.
std::string sequence_problem(const sema::Program& program, const std::vector<std::string>& order);

}  // namespace fas
