# Warnings on our own code; ANTLR's generated files get their own flags (FascAntlr). Warnings are
# errors with FASC_WERROR=ON, which .ci/run, the scripts and developers' builds set. It is off by
# default, so that another compiler's false positives (GCC 12 -O3's stringop-overread in Boost's
# small_vector) cannot break a user's `cmake -DCMAKE_BUILD_TYPE=Release`.
option(FASC_WERROR "Treat warnings as errors" OFF)
add_library(fasc_warnings INTERFACE)
target_compile_options(fasc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wimplicit-fallthrough
  $<$<BOOL:${FASC_WERROR}>:-Werror>)
