#include "huge_pages.h"

#include <malloc.h>
#include <sys/auxv.h>
#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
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

HugePagePlan huge_page_plan(std::string_view command, std::uintmax_t input_bytes, const char* tunables, const char* setting) {
  HugePagePlan plan;
  if (setting && std::string_view(setting) == "0") return plan;
  std::string_view now = tunables ? tunables : "";
  if (now.find("glibc.malloc.hugetlb") != std::string_view::npos) return plan;  // set: by us, or by the user
  const bool user_pad = now.find("glibc.malloc.top_pad") != std::string_view::npos;
  const bool user_threshold = now.find("glibc.malloc.mmap_threshold") != std::string_view::npos;
  const bool runs = runs_rules(command);
  if (runs && input_bytes < kRunRestartInput) {
    plan.way = HugePagePlan::Way::InProcess;
    plan.pad = !user_pad;
    plan.threshold = !user_threshold;
  } else if (runs || input_bytes >= kHugePageInput) {
    plan.way = HugePagePlan::Way::Restart;
    plan.tunables = now;
    if (!plan.tunables.empty()) plan.tunables += ':';
    plan.tunables += kHugePages;
    if (!user_pad) (plan.tunables += ':') += kTopPad;
    if (!user_threshold) (plan.tunables += ':') += kMmapThreshold;
  }
  return plan;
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

// The heap grown now by its pad (blocks below malloc's mmap threshold, taken until the heap
// grows), and what it grew by asked for as huge pages: from the block that made it grow to the
// heap's end, which is just past it by what it grew. Where that is not so (malloc's main arena
// gone to mmap when brk was refused), the range is not the heap's, and is left alone.
void heap_on_huge_pages(bool pad, bool threshold) {
  if (pad) mallopt(M_TOP_PAD, static_cast<int>(kTopPadBytes));
  if (threshold) mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThresholdBytes));
  constexpr std::size_t kBlock = std::size_t{64} << 10, kPage = 4096;
  std::array<void*, 64> blocks{};
  std::size_t n = 0, grew = 0;
  const std::size_t arena = mallinfo2().arena;
  while (n < blocks.size() && grew == 0) {
    void* b = std::malloc(kBlock);
    if (!b) break;
    blocks[n++] = b;
    grew = mallinfo2().arena - arena;
  }
  if (grew > 0) {
    auto from = reinterpret_cast<std::uintptr_t>(blocks[n - 1]) & ~std::uintptr_t{kPage - 1};
    auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
    if (end > from && end - from <= grew + kBlock + kPage) madvise(reinterpret_cast<void*>(from), end - from, MADV_HUGEPAGE);
  }
  for (std::size_t i = 0; i < n; ++i) std::free(blocks[i]);
}

}  // namespace

void use_huge_pages(int argc, char** argv) {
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
  std::uintmax_t bytes = 0;  // of the files named
  for (int i = 1; i < argc; ++i) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(argv[i], ec)) {
      std::uintmax_t n = std::filesystem::file_size(argv[i], ec);
      if (!ec) bytes += n;
    }
  }
  const char* was = std::getenv("GLIBC_TUNABLES");
  HugePagePlan plan = huge_page_plan(subcommand_of(argc, argv), bytes, was, std::getenv("FASC_HUGE_PAGES"));
  if (plan.way == HugePagePlan::Way::None || !kernel_has_huge_pages()) return;
  if (plan.way == HugePagePlan::Way::InProcess) return heap_on_huge_pages(plan.pad, plan.threshold);
  std::optional<std::string> before = was ? std::optional<std::string>(was) : std::nullopt;
  if (setenv(kRestarted, before ? ("set:" + *before).c_str() : "unset", 1) != 0) return;
  if (setenv("GLIBC_TUNABLES", plan.tunables.c_str(), 1) != 0) {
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
