// What a schedule's makespan is known to be (docs/language.md, "What a plan proves").
#pragma once

#include <cstdint>

namespace fas {

enum class Proof : std::uint8_t {
  Optimal,          // the least makespan over every schedule, waiting included (--wait)
  OptimalNondelay,  // the least among schedules that never leave an enabled rule waiting
  BestFound,        // a budget ended the search: the best schedule it had found
};
// "optimal", "optimal-nondelay", "best-found"
[[nodiscard]] const char* proof_name(Proof p);

}  // namespace fas
