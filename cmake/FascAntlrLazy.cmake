# Run as `cmake -DSOURCE=X.cpp -DCLASS=X -P FascAntlrLazy.cmake` on a lexer or parser that the
# ANTLR 4.7.2 tool generated. The generated code builds its ATN (deserialising it, a few
# million instructions for Fas.g4) in a static object's constructor, at the start of every
# process that links it, even one that never parses with the grammar (a run of a compiled
# rule set). This moves that object into the class's constructor as a function-local static:
# built once, on first use, thread-safely. The build fails if the generated code is not the
# shape this expects (another ANTLR version).
file(READ ${SOURCE} text)
set(definition "${CLASS}::Initializer ${CLASS}::_init;")
string(FIND "${text}" "${definition}" at)
string(REGEX MATCH "${CLASS}::${CLASS}\\((CharStream|TokenStream) \\*input\\) : (Lexer|Parser)\\(input\\) {\n" ctor "${text}")
if(at EQUAL -1 OR ctor STREQUAL "")
  message(FATAL_ERROR "${SOURCE}: not the generated code FascAntlrLazy.cmake expects (${CLASS}'s static _init and constructor)")
endif()
string(REPLACE "${definition}" "// ${CLASS}::_init: built on first use, in the constructor (cmake/FascAntlrLazy.cmake)." text "${text}")
string(REPLACE "${ctor}" "${ctor}  static Initializer once;\n" text "${text}")
file(WRITE ${SOURCE} "${text}")
