// The runs' memory on 2 MiB pages. A run is allocations: tables that grow by doubling, facts,
// matches and activations by the thousand. On 4 KiB pages each page of them is a fault of its
// own, and in a virtual machine a fault costs microseconds (Waltz 50: 2,000 faults, a third of
// its 40 ms); over a data file of millions of facts, random accesses to tables of hundreds of
// MiB miss the TLB as well (cell.clp's million facts: 189,000 faults). glibc's malloc maps its
// memory as transparent huge pages under the tunable glibc.malloc.hugetlb=1, and grows its heap
// by glibc.malloc.top_pad more than it is asked (so that the pages come whole, and a table that
// grows takes memory the heap has, not new pages); it reads tunables only when a process starts.
// So fasc, started to run rules (run, simulate, replay, serve) or on an input of 16 MiB or more,
// starts itself again once with the two tunables added (docs/performance.md, "huge pages").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fas::cli {

inline constexpr std::uintmax_t kHugePageInput = 16u << 20;
inline constexpr std::string_view kHugePages = "glibc.malloc.hugetlb=1";
inline constexpr std::string_view kTopPad = "glibc.malloc.top_pad=67108864";  // 64 MiB

// Whether the command named (a subcommand's name, empty for none) runs rules.
bool runs_rules(std::string_view command);

// The subcommand argv names: its first argument that is neither an option nor a global
// option's value (fasc [--stdlib DIR | --max-input SIZE | --error-limit N]... COMMAND ...).
std::string_view subcommand_of(int argc, char** argv);

// What GLIBC_TUNABLES should be for a run of `command` whose named files hold `input_bytes`,
// given its value now (`tunables`, null when unset) and FASC_HUGE_PAGES (`setting`, null when
// unset; "0" is no): the tunables with hugetlb and top_pad added (top_pad only where the user
// has not set it), or nothing when the run goes on as it is (a command that runs no rules on a
// small input, the hugetlb tunable already set either way, or the setting "0").
std::optional<std::string> huge_page_tunables(std::string_view command, std::uintmax_t input_bytes, const char* tunables,
                                              const char* setting);

// Starts fasc again with its arguments and the tunables when huge_page_tunables says so and the
// kernel has transparent huge pages; returns only when it does not (or the restart fails). In
// the process restarted, it puts GLIBC_TUNABLES back as the user had it (set or not), so that
// the processes fasc starts inherit the user's environment, not its tunables.
void restart_for_huge_pages(int argc, char** argv);

}  // namespace fas::cli
