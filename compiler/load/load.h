// The load phase: the files named on the command line and everything they import, read and
// parsed once each, imports before importers. Unreadable files, unknown kinds and import
// cycles are diagnostics.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ast/ast.h"
#include "diag/diagnostic.h"

namespace fas {

// What a load read: every file, and every stdlib file looked for before the one found (what a
// native module found by its inputs depends on: native/input_manifest.h).
struct ReadFiles {
  struct File {
    std::string path;  // as opened (relative to the working folder, or absolute)
    std::uint64_t size = 0;
    std::uint64_t hash = 0;  // file_hash of its bytes
  };
  std::vector<File> read;
  std::vector<std::string> absent;  // looked for, not a file
};

// The hash ReadFiles keeps of a file's bytes (FNV-1a, as the native module cache's keys are).
std::uint64_t file_hash(std::string_view bytes);

struct LoadOptions {
  // Where `import "name";` (a bare name) finds stdlib modules, first match wins.
  std::vector<std::string> stdlib_dirs;
  // `--graph FILE.aog`: read this graph wherever a rule file imports an .aog, so one rule
  // file serves any product.
  std::string graph_override;
  // `--only OPS`: the graph's ops the rules may use (all when empty).
  std::vector<std::string> only_ops;
  // `--max-input SIZE`: the largest source file read, in bytes (parse/source_check.h).
  std::size_t max_source_bytes = std::size_t{256} << 20;
  // `--facts FILE`: the last this many inputs are instance facts, .fas files of init blocks
  // only (anything else in one is a `not-facts` error).
  std::size_t facts_inputs = 0;
  // When given, what the load read goes here.
  ReadFiles* read = nullptr;
};

// A regular file's bytes: nothing when it cannot be read; `too_large` set when it is larger than
// `limit` (then it is not read at all). Sources and the simulator's scenarios are read so.
std::optional<std::string> read_file(const std::filesystem::path& path, std::size_t limit, std::uintmax_t& too_large);

ast::Program load(std::span<const std::string> inputs, const LoadOptions& options,
                  SourceManager& sources, Diagnostics& diags);

}  // namespace fas
