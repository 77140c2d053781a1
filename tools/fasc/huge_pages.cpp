#include "huge_pages.h"

#include <sys/auxv.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace fas::cli {

bool runs_rules(std::string_view command) {
  return command == "run" || command == "simulate" || command == "replay" || command == "serve";
}

std::string_view subcommand_of(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string_view a = argv[i];
    if (a == "--stdlib" || a == "--max-input" || a == "--error-limit") ++i;  // and its value
    else if (!a.starts_with('-')) return a;
  }
  return {};
}

std::optional<std::string> huge_page_tunables(std::string_view command, std::uintmax_t input_bytes, const char* tunables,
                                              const char* setting) {
  if (setting && std::string_view(setting) == "0") return std::nullopt;
  std::string_view now = tunables ? tunables : "";
  if (now.find("glibc.malloc.hugetlb") != std::string_view::npos) return std::nullopt;  // set: by us, or by the user
  if (!runs_rules(command) && input_bytes < kHugePageInput) return std::nullopt;
  std::string out(now);
  if (!out.empty()) out += ':';
  out += kHugePages;
  if (now.find("glibc.malloc.top_pad") == std::string_view::npos) (out += ':') += kTopPad;
  return out;
}

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizerMalloc = true;
#elif defined(__has_feature)
constexpr bool kSanitizerMalloc =
    __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer);
#else
constexpr bool kSanitizerMalloc = false;
#endif

// Transparent huge pages for a region that asks for them: `always` or `madvise`, not `never`.
bool kernel_has_huge_pages() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if (!std::getline(in, modes)) return false;
  return modes.find("[never]") == std::string::npos;
}

// Whether malloc here is glibc's, which reads the tunables: not under a sanitizer's allocator
// (ASan, TSan), and not under valgrind, whose tools replace it (and which would stop tracing
// at the restart: it follows no exec unless told to).
bool glibc_malloc() {
  if (kSanitizerMalloc) return false;
  const char* preload = std::getenv("LD_PRELOAD");
  return !preload || std::string_view(preload).find("vgpreload") == std::string_view::npos;
}

// Set across the restart: GLIBC_TUNABLES as the user had it ("set:VALUE"), or "unset".
constexpr const char* kRestarted = "FASC_HUGE_PAGES_RESTART";

void put_back(const std::optional<std::string>& tunables) {
  if (tunables) setenv("GLIBC_TUNABLES", tunables->c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
}

}  // namespace

void restart_for_huge_pages(int argc, char** argv) {
  // The restarted process: its malloc has read the tunables, so what it starts (the C++
  // compiler a --native build runs) gets the environment the user gave, not fasc's tunables.
  if (const char* restarted = std::getenv(kRestarted)) {
    std::string_view r = restarted;
    put_back(r.starts_with("set:") ? std::optional<std::string>(r.substr(4)) : std::nullopt);
    unsetenv(kRestarted);
    return;
  }
  if (!glibc_malloc()) return;
  // A secure-mode process (setuid, say) has GLIBC_TUNABLES taken from it at its start: it would
  // never see the tunable it was restarted with, and restart for ever.
  if (getauxval(AT_SECURE) != 0) return;
  std::string_view command = subcommand_of(argc, argv);
  std::uintmax_t bytes = 0;  // of the files named; a command that runs rules restarts whatever they hold
  for (int i = 1; i < argc && !runs_rules(command); ++i) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(argv[i], ec)) {
      std::uintmax_t n = std::filesystem::file_size(argv[i], ec);
      if (!ec) bytes += n;
    }
  }
  const char* was = std::getenv("GLIBC_TUNABLES");
  auto tunables = huge_page_tunables(command, bytes, was, std::getenv("FASC_HUGE_PAGES"));
  if (!tunables || !kernel_has_huge_pages()) return;
  std::optional<std::string> before = was ? std::optional<std::string>(was) : std::nullopt;
  if (setenv(kRestarted, before ? ("set:" + *before).c_str() : "unset", 1) != 0) return;
  if (setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) {
    unsetenv(kRestarted);
    return;
  }
  execv("/proc/self/exe", argv);
  // Not restarted (no /proc, say): the run goes on as it is, on small pages, and what it
  // starts sees the environment it was given.
  put_back(before);
  unsetenv(kRestarted);
}

}  // namespace fas::cli
