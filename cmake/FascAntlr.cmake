# fasc_antlr_grammar(TARGET NAME GRAMMAR file.g4 NAMESPACE ns)
# Runs the Debian antlr4 script (tool 4.7.2) at build time; the generated C++ goes to the build
# tree only and is compiled as its own object library with the flags it needs.
find_program(FASC_ANTLR4 antlr4 REQUIRED)

set(FASC_ANTLR_INCLUDE ${ANTLR4_INCLUDE_DIR})
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # clang 14 rejects misc/InterpreterDataReader.h, which antlr4-runtime.h includes: use a copy
  # of the umbrella header without that line.
  set(_shim ${CMAKE_BINARY_DIR}/antlr4-shim)
  file(READ ${ANTLR4_INCLUDE_DIR}/antlr4-runtime.h _umbrella)
  string(REPLACE "#include \"misc/InterpreterDataReader.h\"" "" _umbrella "${_umbrella}")
  file(WRITE ${_shim}/antlr4-runtime.h "${_umbrella}")
  set(FASC_ANTLR_INCLUDE ${_shim} ${ANTLR4_INCLUDE_DIR})
endif()

# The ANTLR runtime a target links: the shared one, but for a target that links it with the
# property FASC_STATIC_ANTLR set (the fasc executable: a process start with one library fewer to
# map and relocate, 1 ms of this machine's 7); installed, the shared one.
set(FASC_ANTLR_RUNTIME
    "$<BUILD_INTERFACE:$<IF:$<BOOL:$<TARGET_PROPERTY:FASC_STATIC_ANTLR>>,antlr4_static,antlr4_shared>>$<INSTALL_INTERFACE:antlr4_shared>")

set(_fasc_antlr_lazy ${CMAKE_CURRENT_LIST_DIR}/FascAntlrLazy.cmake)

function(fasc_antlr_grammar target)
  cmake_parse_arguments(A "" "GRAMMAR;NAMESPACE" "" ${ARGN})
  get_filename_component(name ${A_GRAMMAR} NAME_WE)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/gen/${name})
  set(sources ${out}/${name}Lexer.cpp ${out}/${name}Parser.cpp ${out}/${name}Visitor.cpp
              ${out}/${name}BaseVisitor.cpp)
  add_custom_command(
    OUTPUT ${sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${FASC_ANTLR4} -Dlanguage=Cpp -visitor -no-listener -Werror -package ${A_NAMESPACE}
            -Xexact-output-dir -o ${out} ${A_GRAMMAR}
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${out}/${name}Lexer.cpp -DCLASS=${name}Lexer -P ${_fasc_antlr_lazy}
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${out}/${name}Parser.cpp -DCLASS=${name}Parser -P ${_fasc_antlr_lazy}
    DEPENDS ${A_GRAMMAR} ${_fasc_antlr_lazy}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "ANTLR ${name}.g4"
    VERBATIM)
  add_library(${target} OBJECT ${sources})
  target_include_directories(${target} SYSTEM PUBLIC ${out} ${FASC_ANTLR_INCLUDE})
  target_compile_options(${target} PRIVATE -w -fno-char8_t
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-deprecated>)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${target} PUBLIC ${FASC_ANTLR_RUNTIME})
endfunction()
