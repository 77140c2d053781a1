# FASC_SANITIZE=ON instruments everything we compile (and links the runtimes) with ASan+UBSan.
# The sanitizer builds compile at -O1 with line tables only (-g1), whatever the build type: the
# same checks and stack traces with file:line, in about half the compile time of -O2 -g (the
# options come after the build type's, so they win).
if(FASC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
  # GCC's maybe-uninitialized is unreliable under the sanitizers' instrumentation (it fires inside
  # libstdc++ headers); the plain build keeps it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# FASC_TSAN=ON: ThreadSanitizer (the parallel search and sessions in threads; scripts/test.sh
# with FASC_SANITIZE=thread runs the tests whose names say "threads").
option(FASC_TSAN "Build with ThreadSanitizer" OFF)
if(FASC_TSAN)
  if(FASC_SANITIZE)
    message(FATAL_ERROR "FASC_TSAN and FASC_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=thread)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized -Wno-tsan)
  endif()
endif()

# FASC_FUZZ=ON (clang only; tests/fuzz/run sets it): everything is instrumented for libFuzzer's
# coverage and the sanitizers, and tests/fuzz/ adds the libFuzzer targets.
option(FASC_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(FASC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FASC_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
