# The runtime: what a host program links to load and run compiled rule sets. It never depends on
# the compiler.
add_library(fas_runtime STATIC
  base/distribution.cpp
  base/symbol_table.cpp
  base/value.cpp)
target_include_directories(fas_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fas_runtime PUBLIC Boost::headers fmt::fmt PRIVATE fasc_warnings)
