#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "detail/artifact.h"

namespace fas {

CompiledRules load_rule_set_file(const std::string& path, ArtifactInfo* info) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);  // through symlinks: what would be read
  if (ec || !fs::exists(st)) throw ArtifactError("cannot read this file: it does not exist");
  if (!fs::is_regular_file(st)) throw ArtifactError("not a regular file (a directory, a device or a pipe)");
  std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw ArtifactError(fmt::format("cannot read this file: {}", ec.message()));
  if (size > kMaxFasbBytes)
    throw ArtifactError(fmt::format("{} bytes: a compiled rule set may have at most {} MiB", size, kMaxFasbBytes >> 20));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ArtifactError(fmt::format("cannot read this file: {}", std::strerror(errno)));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) throw ArtifactError("cannot read this file: it changed while read");
  return load_rule_set(bytes, info);
}

}  // namespace fas
