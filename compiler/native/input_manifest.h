// A native module found from a compilation's input files, without compiling them again (ccache's
// direct mode). The module cache (native/build_native.h) is keyed by the generated sources, so a
// second build of the same rules still ran the front end and the generator: 3 s of a 10,000-rule
// set's. A manifest in the cache, keyed by the inputs as given (the command's arguments and
// options, the working folder, what fasc and the C++ compiler are), names the module they made,
// every file the front end read (with its size and hash) and every file it looked for and did not
// find (a stdlib module is the first of the folders that has it: one put in an earlier folder
// would be taken instead). The module is taken when all of these are as they were.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "load/load.h"  // ReadFiles

namespace fas {

// The key of a compilation's inputs: `parts` (its arguments and options, the C++ compiler and its
// flags, as the caller lists them), the working folder, and the fasc program's path, size and
// modification time (as ccache knows a compiler: a rebuilt fasc, whose generator may differ,
// finds nothing). Nothing when fasc's own file cannot be known.
std::optional<std::uint64_t> inputs_key(std::span<const std::string> parts);

// The module the compilation of `key` made, when a manifest names it, it is still whole in the
// cache, every file read is as it was and none looked for has appeared; else nothing.
std::optional<std::string> module_for_inputs(const std::string& cache, std::uint64_t key);

// Where the manifest of `key` goes in the cache, and what it holds: what a compilation read and
// the module it made (a file of the cache, by its full path); empty when a path cannot be written
// on one line (then the next build compiles again). The caller writes it whole or not at all.
std::string manifest_path(const std::string& cache, std::uint64_t key);
std::string manifest_text(const ReadFiles& files, const std::string& module);

}  // namespace fas
