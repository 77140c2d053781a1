# A host program built against the installed package (docs/embedding.md):
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
cmake_minimum_required(VERSION 3.25)
project(fas_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(fas 0.1 CONFIG REQUIRED)

# The rule set, compiled at build time by the installed fasc: to a .fasb, which the program loads
# from a file, and to C++, which holds it inside the program.
set(cell_dir ${CMAKE_CURRENT_SOURCE_DIR}/../two-robot-cell)
file(GLOB_RECURSE cell_sources CONFIGURE_DEPENDS ${cell_dir}/*.fas ${cell_dir}/*.aog)
set(out ${CMAKE_CURRENT_BINARY_DIR}/two_robot_cell)
add_custom_command(OUTPUT ${out}.fasb
                   COMMAND fas::fasc compile ${cell_dir}/stream.fas -o ${out}.fasb
                   DEPENDS ${cell_sources} VERBATIM)
add_custom_command(OUTPUT ${out}.cpp ${out}.hpp
                   COMMAND fas::fasc compile ${cell_dir}/stream.fas --emit cpp ${out}
                   DEPENDS ${cell_sources} VERBATIM)
add_custom_target(two_robot_cell_fasb ALL DEPENDS ${out}.fasb)

add_executable(embed main.cpp ${out}.cpp)
target_include_directories(embed PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(embed PRIVATE FAS_EMBED_RULES)
target_compile_options(embed PRIVATE -Wall -Wextra)
target_link_libraries(embed PRIVATE fas::runtime)
