# The native back end's support headers, embedded in the runtime (native/native_module.h): the
# compiler writes them beside a module's generated sources, and the runtime checks a module's
# hash of them. Each as a raw string; the configure step reruns when one changes. Copied too,
# under the names a module includes them by, into FASC_NATIVE_SUPPORT_INCLUDE (what a test of the
# support code itself compiles against).
set(FASC_NATIVE_SUPPORT_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/native_support CACHE INTERNAL "")
set(FASC_EMBEDDED_TEXTS "")
set(FASC_EMBEDDED_TABLE "")
set(_embed_index 0)
foreach(_pair "native/native_abi.h=fasc_native_abi.h" "native/native_support.h=fasc_native_support.h"
              "match/join_index.h=fasc_join_index.h" "match/value_ops.h=fasc_value_ops.h")
  string(REPLACE "=" ";" _pair "${_pair}")
  list(GET _pair 0 _src)
  list(GET _pair 1 _name)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${_src} _text)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${_src} ${FASC_NATIVE_SUPPORT_INCLUDE}/${_name} COPYONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_src})
  string(APPEND FASC_EMBEDDED_TEXTS "constexpr char kText${_embed_index}[] = R\"fasc_embedded(${_text})fasc_embedded\";\n")
  string(APPEND FASC_EMBEDDED_TABLE "    {\"${_name}\", {kText${_embed_index}, sizeof kText${_embed_index} - 1}},\n")
  math(EXPR _embed_index "${_embed_index} + 1")
endforeach()
configure_file(native/embedded_sources.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/native_embedded.cpp @ONLY)

# The runtime: what a host program links to load and run compiled rule sets. It never depends on
# the compiler.
add_library(fas_runtime STATIC
  agenda/agenda.cpp
  api/error.cpp
  api/fact.cpp
  api/rule_set.cpp
  api/session.cpp
  artifact/fasb.cpp
  artifact/fasb_file.cpp
  artifact/validate.cpp
  andor/graph_dump.cpp
  andor/solution_trees.cpp
  andor/tree_times.cpp
  base/distribution.cpp
  base/symbol_table.cpp
  base/time.cpp
  base/utf8.cpp
  base/value.cpp
  engine/choice.cpp
  engine/environment.cpp
  engine/firing.cpp
  engine/chain_session.cpp
  engine/replay.cpp
  explain/explain.cpp
  match/eval.cpp
  match/naive_matcher.cpp
  match/rete_matcher.cpp
  match/working_memory.cpp
  native/native_matcher.cpp
  native/module_file.cpp
  native/native_module.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/native_embedded.cpp
  network/network_dump.cpp
  network/static_facts.cpp
  sim/sample.cpp
  sim/scenario.cpp
  sim/simulator.cpp
  sim/svg.cpp
  search/budget.cpp
  search/commute.cpp
  search/symmetry.cpp
  search/table_memory.cpp
  search/dive.cpp
  search/estimator.cpp
  search/ida_star.cpp
  search/parallel.cpp)
# The public headers (fas/, installed) are all a host sees; the runtime's own headers (detail/,
# engine/, ...) reach only the targets in this tree that link fas_runtime_internal.
target_include_directories(fas_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(fas_runtime PRIVATE $<BUILD_INTERFACE:Boost::headers> fmt::fmt Threads::Threads ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:fasc_warnings>)
set_target_properties(fas_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME fas-runtime)
add_library(fas::runtime ALIAS fas_runtime)

add_library(fas_runtime_internal INTERFACE)
target_include_directories(fas_runtime_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fas_runtime_internal INTERFACE fas_runtime Boost::headers fmt::fmt)
