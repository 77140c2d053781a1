// Large inputs run on 2 MiB pages. A run over a data file of millions of facts is random
// accesses to tables of hundreds of MiB; on 4 KiB pages most of them miss the TLB, and every
// page is a fault of its own (cell.clp's million facts: 189,000 faults). glibc's malloc maps
// its memory as transparent huge pages when the tunable glibc.malloc.hugetlb=1 is set, and it
// reads tunables only when a process starts: so fasc, started on an input of 16 MiB or more,
// starts itself again once with the tunable added (docs/performance.md, "huge pages").
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace fas::cli {

inline constexpr std::uintmax_t kHugePageInput = 16u << 20;

// What GLIBC_TUNABLES should be for a run whose named files hold `input_bytes`, given its value
// now (`tunables`, null when unset) and FASC_HUGE_PAGES (`setting`, null when unset; "0" is no):
// the tunables with glibc.malloc.hugetlb=1 added, or nothing when the run goes on as it is (a
// small input, the tunable already set either way, or the setting "0").
std::optional<std::string> huge_page_tunables(std::uintmax_t input_bytes, const char* tunables, const char* setting);

// Starts fasc again with its arguments and the tunable when huge_page_tunables says so and the
// kernel has transparent huge pages; returns only when it does not (or the restart fails).
void restart_for_huge_pages(int argc, char** argv);

}  // namespace fas::cli
