add_executable(gen_waltz gen_waltz.cpp)
target_link_libraries(gen_waltz PRIVATE fasc_warnings)
