#include "output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <unistd.h>

namespace fas::cli {

std::string write_file_atomically(const std::string& path, std::string_view contents) {
  namespace fs = std::filesystem;
  if (path.empty()) return "an output path is empty";
  // A symlink is written through: its target is replaced and the link stays. Only a regular file
  // (or nothing) may be replaced: `-o /dev/null` run as root must not replace the device.
  std::error_code ec;
  fs::path target(path);
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    fs::path to = fs::read_symlink(target, ec);
    if (ec || hops == 40) return fmt::format("cannot write '{}': its symlink cannot be followed", path);
    target = to.is_absolute() ? to : target.parent_path() / to;
  }
  fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    return fmt::format("cannot write '{}': it is {}, not a regular file", path,
                       fs::is_directory(st) ? "a directory" : "a device, a pipe or a socket");
  fs::path tmp = target;
  tmp += fmt::format(".tmp{}", ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      int err = errno;  // before anything else can change it
      return fmt::format("cannot write '{}': {}", path, std::strerror(err));
    }
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      int err = errno;
      fs::remove(tmp, ec);
      return fmt::format("cannot write '{}': {}", path, std::strerror(err));
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::string why = ec.message();
    fs::remove(tmp, ec);
    return fmt::format("cannot write '{}': {}", path, why);
  }
  return {};
}

}  // namespace fas::cli
