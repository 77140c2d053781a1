#include "native/input_manifest.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "detail/artifact.h"
#include "native/module_file.h"

namespace fas {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMagic = "fasc inputs 1";

// Whether the file `want` names still has the size and hash recorded (read as the loader reads,
// no further than that size: a file that grew is not read).
bool unchanged(const ReadFiles::File& want) {
  std::uintmax_t too_large = 0;
  std::optional<std::string> bytes = read_file(want.path, want.size, too_large);
  return bytes && bytes->size() == want.size && file_hash(*bytes) == want.hash;
}

}  // namespace

std::optional<std::uint64_t> inputs_key(std::span<const std::string> parts) {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  auto size = fs::file_size(self, ec);
  if (ec) return std::nullopt;
  auto time = fs::last_write_time(self, ec);
  if (ec) return std::nullopt;
  fs::path cwd = fs::current_path(ec);
  if (ec) return std::nullopt;
  std::uint64_t h = fnv1a(kMagic);
  auto add = [&](std::string_view s) { h = fnv1a(std::string_view("\0", 1), fnv1a(s, h)); };  // NUL-separated
  add(self.string());
  add(std::to_string(size));
  add(std::to_string(time.time_since_epoch().count()));
  add(cwd.string());
  add(std::to_string(parts.size()));
  for (const std::string& p : parts) add(p);
  return h;
}

std::optional<std::string> module_for_inputs(const std::string& cache, std::uint64_t key) {
  std::ifstream in(manifest_path(cache, key));
  std::string line;
  if (!in || !std::getline(in, line) || line != kMagic) return std::nullopt;
  std::optional<std::string> module;
  bool ended = false;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string what;
    fields >> what;
    if (what == "module") {
      std::string path;
      std::getline(fields >> std::ws, path);
      module = path;
    } else if (what == "read") {
      ReadFiles::File want;
      fields >> want.size >> std::hex >> want.hash >> std::dec;
      std::getline(fields >> std::ws, want.path);
      if (want.path.empty()) return std::nullopt;
      if (!unchanged(want)) return std::nullopt;
    } else if (what == "absent") {
      std::string path;
      std::getline(fields >> std::ws, path);
      std::error_code ec;
      if (fs::is_regular_file(path, ec)) return std::nullopt;
    } else if (what == "end") {
      ended = true;
    } else {
      return std::nullopt;  // not a manifest this fasc wrote
    }
  }
  std::error_code ec;
  if (!ended || !module || !fs::is_regular_file(*module, ec) || module_file_problem(*module)) return std::nullopt;
  return module;
}

std::string manifest_path(const std::string& cache, std::uint64_t key) {
  return (fs::path(cache) / fmt::format("fasc-inputs-{:016x}.txt", key)).string();
}

std::string manifest_text(const ReadFiles& files, const std::string& module) {
  // (A path is the rest of its line, read after the blanks that end the field before it.)
  auto one_line = [](const std::string& s) {
    return !s.empty() && !std::isspace(static_cast<unsigned char>(s[0])) && s.find_first_of("\n\r") == std::string::npos;
  };
  if (!one_line(module)) return "";
  std::string text = std::string(kMagic) + "\n" + "module " + module + "\n";
  for (const auto& f : files.read) {
    if (!one_line(f.path)) return "";
    text += fmt::format("read {} {:016x} {}\n", f.size, f.hash, f.path);
  }
  for (const auto& p : files.absent) {
    if (!one_line(p)) return "";
    text += "absent " + p + "\n";
  }
  return text + "end\n";  // a manifest cut short is no manifest
}

}  // namespace fas
