# The runtime: what a host program links to load and run compiled rule sets. It never depends on
# the compiler.
add_library(fas_runtime STATIC
  agenda/agenda.cpp
  artifact/fasb.cpp
  artifact/fasb_file.cpp
  artifact/validate.cpp
  andor/graph_dump.cpp
  andor/solution_trees.cpp
  base/distribution.cpp
  base/symbol_table.cpp
  base/time.cpp
  base/utf8.cpp
  base/value.cpp
  engine/environment.cpp
  engine/firing.cpp
  engine/session.cpp
  match/eval.cpp
  match/naive_matcher.cpp
  match/rete_matcher.cpp
  match/working_memory.cpp
  network/network_dump.cpp
  sim/sample.cpp
  sim/scenario.cpp
  sim/simulator.cpp
  sim/svg.cpp
  search/budget.cpp
  search/commute.cpp
  search/dive.cpp
  search/estimator.cpp
  search/ida_star.cpp)
target_include_directories(fas_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fas_runtime PUBLIC Boost::headers fmt::fmt PRIVATE fasc_warnings)
