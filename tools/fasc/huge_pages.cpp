#include "huge_pages.h"

#include <sys/auxv.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace fas::cli {

std::optional<std::string> huge_page_tunables(std::uintmax_t input_bytes, const char* tunables, const char* setting) {
  if (setting && std::string_view(setting) == "0") return std::nullopt;
  std::string_view now = tunables ? tunables : "";
  if (now.find("glibc.malloc.hugetlb") != std::string_view::npos) return std::nullopt;  // set: by us, or by the user
  if (input_bytes < kHugePageInput) return std::nullopt;
  std::string out(now);
  if (!out.empty()) out += ':';
  return out + "glibc.malloc.hugetlb=1";
}

namespace {

// Transparent huge pages for a region that asks for them: `always` or `madvise`, not `never`.
bool kernel_has_huge_pages() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if (!std::getline(in, modes)) return false;
  return modes.find("[never]") == std::string::npos;
}

}  // namespace

void restart_for_huge_pages(int argc, char** argv) {
  // A secure-mode process (setuid, say) has GLIBC_TUNABLES taken from it at its start: it would
  // never see the tunable it was restarted with, and restart for ever.
  if (getauxval(AT_SECURE) != 0) return;
  std::uintmax_t bytes = 0;
  for (int i = 1; i < argc; ++i) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(argv[i], ec)) {
      std::uintmax_t n = std::filesystem::file_size(argv[i], ec);
      if (!ec) bytes += n;
    }
  }
  const char* was = std::getenv("GLIBC_TUNABLES");
  auto tunables = huge_page_tunables(bytes, was, std::getenv("FASC_HUGE_PAGES"));
  if (!tunables || !kernel_has_huge_pages()) return;
  std::optional<std::string> before = was ? std::optional<std::string>(was) : std::nullopt;
  if (setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not restarted (no /proc, say): the run goes on as it is, on small pages, and what it
  // starts sees the environment it was given.
  if (before) setenv("GLIBC_TUNABLES", before->c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
}

}  // namespace fas::cli
