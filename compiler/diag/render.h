// Prints diagnostics as `file:line:col: error: message [kind]`, the source line and a caret.
#pragma once

#include <string>

#include "diag/diagnostic.h"

namespace fas {

std::string render(const Diagnostic& d, const SourceManager& sources);
// All of them in order (at most `error_limit` errors when it is above 0, then a note of how many
// more), then a count line ("2 errors, 1 warning") when there are any.
std::string render_all(const Diagnostics& diags, const SourceManager& sources, int error_limit = 0);

}  // namespace fas
