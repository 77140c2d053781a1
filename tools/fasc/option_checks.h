// Validators for numeric options, so that a value that would wrap (`--max-nodes -1`), loop or
// mean nothing (`--time-limit nan`, `0`) is a usage error with the option's range, not a silent
// "no limit".
#pragma once

#include <cstdint>

#include <CLI/CLI.hpp>

namespace fas::cli {

// A decimal integer in [lo, hi], digits only.
CLI::Validator integer_in(std::uint64_t lo, std::uint64_t hi);
// A path that is not empty (`-o ""` would write nothing and say nothing).
CLI::Validator non_empty_path();
// A finite number of seconds greater than 0.
CLI::Validator positive_seconds();

}  // namespace fas::cli
