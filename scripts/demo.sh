#!/usr/bin/env bash
# The main job on a shipped example, from nothing: installs the Debian packages, builds fasc,
# checks seed 000's Table 1 rules (examples/base-cylinder) and prints their checked form.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --target fasc >/dev/null
./build/fasc check examples/base-cylinder/base_cylinder.fas
./build/fasc compile examples/base-cylinder/base_cylinder.fas --dump=checked
