# Warnings as errors on our own code. ANTLR's generated files get their own flags (FascAntlr).
add_library(fasc_warnings INTERFACE)
target_compile_options(fasc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor -Wimplicit-fallthrough)
