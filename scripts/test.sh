#!/usr/bin/env bash
# The whole test suite from nothing: installs the Debian packages, configures, builds, runs
# every unit and golden test. FASC_SANITIZE=1 does the same in an ASan+UBSan build (build-asan);
# FASC_SANITIZE=thread builds the unit tests with ThreadSanitizer (build-tsan) and runs those that
# use threads (their names say "threads");
# FASC_BUILD_TYPE=Release FASC_WERROR=OFF in the build a user makes (build-release), as .ci/run does.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh

type=${FASC_BUILD_TYPE:-RelWithDebInfo}
werror=${FASC_WERROR:-ON}
build=${FASC_BUILD_DIR:-build}
[ "$type" = Release ] && build=${FASC_BUILD_DIR:-build-release}
sanitize=OFF
if [ "${FASC_SANITIZE:-0}" = 1 ]; then
  build=${FASC_BUILD_DIR:-build-asan}
  sanitize=ON
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  # The native modules the tests build are sanitized too (docs/native.md), at -O0: the same
  # checks, and the random rule sets' batch compiles in 62 s where -O1 takes 221 (the plain and
  # Release suites test the optimised modules).
  export FASC_NATIVE_CXXFLAGS=${FASC_NATIVE_CXXFLAGS:--fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O0}
fi
if [ "${FASC_SANITIZE:-0}" = thread ]; then
  build=${FASC_BUILD_DIR:-build-tsan}
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
  # The native modules the threads tests build are instrumented too (docs/native.md), at -O0.
  export FASC_NATIVE_CXXFLAGS=${FASC_NATIVE_CXXFLAGS:--fsanitize=thread -O0}
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="$type" -DFASC_TSAN=ON -DFASC_WERROR="$werror" >/dev/null
  cmake --build "$build" --target fasc_unit_tests
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -R "threads"
  exit 0
fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="$type" -DFASC_SANITIZE="$sanitize" -DFASC_WERROR="$werror" >/dev/null
cmake --build "$build"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
