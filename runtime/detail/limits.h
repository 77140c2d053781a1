// Limits that the compiler and the compiled file's loader share, so that whatever compiles also
// loads (docs/reliability.md).
#pragma once

namespace fas {

// The deepest expression: nested brackets, calls, unary minus and chained operators together.
// The parser recurses once a level; 200 levels stay far inside an 8 MiB stack, sanitizers on.
inline constexpr int kMaxExprDepth = 200;

}  // namespace fas
