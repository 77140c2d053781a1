#!/usr/bin/env bash
# The main job on a shipped example, from nothing: installs the Debian packages, builds fasc,
# and plans seed 001's workstation (two manipulators, the flashlight, parts arriving S H R C):
# the schedule of fewest operations, proven by IDA* (optimal-nondelay: among the schedules that
# never leave an enabled rule waiting, the seed's rule).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFASC_WERROR=ON >/dev/null
cmake --build build --target fasc >/dev/null
./build/fasc run examples/workstation/workstation.fas --facts examples/workstation/orders/SHRC.fas
