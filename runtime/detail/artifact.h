// The compiled rule set file (.fasb, docs/fasb.md): magic, format version, compiler version, a
// hash of the sources, then sections with lengths, then a checksum. The loader checks every
// length, id and reference before the rule set is used: a truncated, corrupted or foreign file
// is refused with a message, never a crash.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "detail/compiled_rules.h"
#include "fas/error.h"

namespace fas {

inline constexpr std::uint32_t kFasbVersion = 2;

struct ArtifactInfo {
  std::uint32_t format_version = kFasbVersion;
  std::string compiler_version;
  std::uint64_t source_hash = 0;
};

class ArtifactError : public Error {
 public:
  explicit ArtifactError(const std::string& message) : Error(ErrorKind::Load, message) {}
};

std::string save_rule_set(const CompiledRules& rs, const ArtifactInfo& info);
// Throws ArtifactError saying what is wrong with `bytes`.
CompiledRules load_rule_set(std::string_view bytes, ArtifactInfo* info = nullptr);
// The same from a file: a regular file of at most kMaxFasbBytes (a FIFO, a device or
// /dev/zero behind a symlink is refused before anything is read).
inline constexpr std::size_t kMaxFasbBytes = std::size_t{1} << 30;
CompiledRules load_rule_set_file(const std::string& path, ArtifactInfo* info = nullptr);
// Whether `bytes` begin as a .fasb file does.
bool looks_like_fasb(std::string_view bytes);

// FNV-1a, 64 bits: the sources' hash and the file's checksum.
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ull);

}  // namespace fas
