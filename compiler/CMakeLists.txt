# The compiler: .fas and .aog sources to a checked program, the rule IR and a RETE network.
add_library(fas_compiler STATIC
  andor/check_graph.cpp
  build_info.cpp
  instance_facts.cpp
  compile.cpp
  ast/ast_dump.cpp
  compile_rule_set.cpp
  diag/diagnostic.cpp
  emit/emit_cpp.cpp
  native/build_native.cpp
  native/emit_native.cpp
  native/input_manifest.cpp
  diag/render.cpp
  front_end.cpp
  ir/ir_dump.cpp
  ir/join_order.cpp
  ir/lower.cpp
  load/load.cpp
  parse/error_listener.cpp
  parse/fact_scanner.cpp
  parse/source_check.cpp
  parse/parse_aog.cpp
  parse/parse_fas.cpp
  parse/lex.cpp
  format/format.cpp
  rete/build_network.cpp
  sema/check.cpp
  sema/check_expr.cpp
  sema/check_rule.cpp
  sema/graph_facts.cpp
  sema/warn_estimate.cpp
  sema/checked_dump.cpp
  sema/shape_index.cpp
  source/source_manager.cpp
  $<TARGET_OBJECTS:fasc_grammar_fas>
  $<TARGET_OBJECTS:fasc_grammar_aog>)
# Public: fas/compile.h (installed). The compiler's own headers reach only this tree.
target_include_directories(fas_compiler PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(fas_compiler PROPERTIES EXPORT_NAME compiler OUTPUT_NAME fas-compiler)
add_library(fas::compiler ALIAS fas_compiler)
target_link_libraries(fas_compiler PUBLIC fas_runtime $<BUILD_INTERFACE:fas_runtime_internal>
                                    PRIVATE fmt::fmt $<BUILD_INTERFACE:Boost::headers> $<BUILD_INTERFACE:fasc_warnings> ${FASC_ANTLR_RUNTIME})
# Only parse/ sees the generated parser and the ANTLR headers.
set_source_files_properties(parse/error_listener.cpp parse/parse_aog.cpp parse/parse_fas.cpp parse/lex.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-char8_t")
target_include_directories(fas_compiler SYSTEM PRIVATE
  $<TARGET_PROPERTY:fasc_grammar_fas,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:fasc_grammar_aog,INTERFACE_INCLUDE_DIRECTORIES>)
