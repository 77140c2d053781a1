// Compiles a native module's generated sources (native/emit_native.h) with the system's C++
// compiler into a shared module, through a cache keyed by the sources, the compiler and its
// flags: a second build of the same rule set is a file lookup, and builds of the same module in
// several processes at once compile it once (a lock file beside it in the cache).
#pragma once

#include <string>
#include <vector>

#include "native/emit_native.h"

namespace fas {

struct NativeBuild {
  std::string module;  // the module file (in the cache, or a temporary folder when it has none)
  bool cached = false; // found built already
  std::string error;   // empty on success; else what failed (the compiler's messages included)
};

// The compiler: $CXX, else c++, g++ or clang++ on the PATH. Empty, with `error` saying what to
// install, when there is none.
std::string find_cxx(std::string& error);
// The compiler and its flags for a module optimised at `opt` (what build_native runs, less the
// files; $FASC_NATIVE_CXXFLAGS included); empty, with `error` saying what to install, without a
// compiler.
std::vector<std::string> native_compile_command(std::string& error, const std::string& opt = "-O2");
// $FASC_CACHE_DIR, else $XDG_CACHE_HOME/fasc, else $HOME/.cache/fasc (empty: none of them).
std::string native_cache_dir();
// Builds (or finds) the module of `sources`, optimised at `opt` (-O2: what fasc uses; a test of
// many rule sets takes -O1 to compile in half the time). Extra compiler flags come from
// $FASC_NATIVE_CXXFLAGS (split at spaces; the sanitizer builds pass theirs so).
NativeBuild build_native(const NativeSources& sources, const std::string& opt = "-O2");

}  // namespace fas
