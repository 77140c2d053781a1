add_executable(gen_cell gen_cell.cpp)
target_link_libraries(gen_cell PRIVATE fasc_warnings)
