// The runs' memory on 2 MiB pages. A run is allocations: tables that grow by doubling, facts,
// matches and activations by the thousand. On 4 KiB pages each page of them is a fault of its
// own, and in a virtual machine a fault costs microseconds (Waltz 50: 2,000 faults, a third of
// its 40 ms); over a data file of millions of facts, random accesses to tables of hundreds of
// MiB miss the TLB as well (cell.clp's million facts: 189,000 faults). Two ways:
// - In the process (a command that runs rules on less than 1 MiB of input): malloc's heap
//   grown at once by a pad of 64 MiB (mallopt's M_TOP_PAD, as the tunable
//   glibc.malloc.top_pad), its mmap threshold raised so that tables up to 32 MiB come from the
//   heap, and that memory asked for as transparent huge pages (madvise). A run whose memory
//   outgrows the pad takes the rest on 4 KiB pages: a run's memory grows with its data (cell.clp:
//   about 20 times its data file), and one of 15.7 MB took 2.44 s in the process against 0.99-
//   1.27 s restarted.
// - By a restart (a run on 1 MiB of input or more, which will outgrow the pad and takes long
//   enough for a second start not to count; any command on 16 MiB or more): fasc starts itself
//   again, once, with glibc.malloc.hugetlb=1 (malloc maps all its memory as transparent huge
//   pages), glibc.malloc.top_pad and glibc.malloc.mmap_threshold added to GLIBC_TUNABLES, which
//   malloc reads only when a process starts. A restart costs a second start (Waltz 50: 8 ms of 35), which is why a small
//   input does without (docs/performance.md, "huge pages").
// The transposition table maps its own huge pages in either case (search/table_memory.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace fas::cli {

inline constexpr std::uintmax_t kHugePageInput = 16u << 20;  // any command
inline constexpr std::uintmax_t kRunRestartInput = 1u << 20;  // a command that runs rules
inline constexpr std::string_view kHugePages = "glibc.malloc.hugetlb=1";
inline constexpr std::string_view kTopPad = "glibc.malloc.top_pad=67108864";  // 64 MiB
// Allocations below it come from the heap, so from its huge pages, and a table that grows by
// doubling takes again the memory its last size freed, which a mapping of its own would have the
// kernel zero afresh (cell.clp 1M: 2.25 -> 2.0 s, peak 471 -> 497 MiB). glibc's largest.
inline constexpr std::string_view kMmapThreshold = "glibc.malloc.mmap_threshold=33554432";  // 32 MiB
// A tunable's value, for mallopt.
constexpr std::size_t tunable_value(std::string_view tunable) {
  std::size_t v = 0;
  for (char c : tunable.substr(tunable.find('=') + 1)) v = v * 10 + static_cast<std::size_t>(c - '0');
  return v;
}
inline constexpr std::size_t kTopPadBytes = tunable_value(kTopPad);
inline constexpr std::size_t kMmapThresholdBytes = tunable_value(kMmapThreshold);
static_assert(kTopPadBytes == std::size_t{64} << 20 && kMmapThresholdBytes == std::size_t{32} << 20);

// Whether the command named (a subcommand's name, empty for none) runs rules.
bool runs_rules(std::string_view command);

// The subcommand argv names: its first argument that is neither an option nor a global
// option's value (fasc [--stdlib DIR | --max-input SIZE | --error-limit N]... COMMAND ...).
std::string_view subcommand_of(int argc, char** argv);

// How a run of `command` whose named files hold `input_bytes` takes huge pages, given
// GLIBC_TUNABLES now (`tunables`, null when unset) and FASC_HUGE_PAGES (`setting`, null when
// unset; "0" is no). None: a command that runs no rules on less than kHugePageInput, the
// hugetlb tunable already set either way (by the user, or by the restart), or the setting "0".
// In the process: a command that runs rules on less than kRunRestartInput (`pad`, `threshold`:
// set the top pad and the mmap threshold, which the user has not). A restart: otherwise, with
// `tunables` the GLIBC_TUNABLES to restart with (the
// user's, with hugetlb, and top_pad and mmap_threshold where the user has not set them).
struct HugePagePlan {
  enum class Way { None, InProcess, Restart } way = Way::None;
  bool pad = false, threshold = false;
  std::string tunables;
};
HugePagePlan huge_page_plan(std::string_view command, std::uintmax_t input_bytes, const char* tunables, const char* setting);

// Does what huge_page_plan says where the kernel has transparent huge pages and malloc is
// glibc's: a restart returns only when it fails (and the run goes on, on 4 KiB pages). In the
// process restarted, it puts GLIBC_TUNABLES back as the user had it (set or not), so that the
// processes fasc starts inherit the user's environment, not its tunables.
void use_huge_pages(int argc, char** argv);

}  // namespace fas::cli
