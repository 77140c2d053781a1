# A host that compiles rule sets at run time (fas::compiler), built against the installed package
# by tests/embed/run.py.
cmake_minimum_required(VERSION 3.25)
project(fas_compile_host LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fas 0.1 CONFIG REQUIRED)
add_executable(compile_host main.cpp)
target_compile_definitions(compile_host PRIVATE FAS_STDLIB="${fas_STDLIB_DIR}")
target_compile_options(compile_host PRIVATE -Wall -Wextra -Werror)
target_link_libraries(compile_host PRIVATE fas::compiler)
