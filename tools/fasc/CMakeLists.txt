add_executable(fasc main.cpp check_command.cpp compile_command.cpp graph_command.cpp interrupt.cpp native_rules.cpp json_shape.cpp option_checks.cpp
                    output_file.cpp rule_set_input.cpp run_command.cpp serve_command.cpp simulate_command.cpp
                    explain_command.cpp explain_text.cpp replay_command.cpp schedule_file.cpp fmt_command.cpp fact_text.cpp
                    huge_pages.cpp)
# serve's protocol, a library of its own so that its fuzz target links it (tests/fuzz).
add_library(fasc_serve STATIC serve_protocol.cpp)
target_include_directories(fasc_serve PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fasc_serve PUBLIC fas_runtime_internal PRIVATE nlohmann_json::nlohmann_json fmt::fmt fasc_warnings)
target_link_libraries(fasc PRIVATE fas_compiler fasc_serve CLI11::CLI11 nlohmann_json::nlohmann_json fasc_warnings)
target_compile_definitions(fasc PRIVATE FASC_STDLIB_DIR="${PROJECT_SOURCE_DIR}/stdlib")
set_target_properties(fasc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} FASC_STATIC_ANTLR ON)
add_executable(fas::fasc ALIAS fasc)
fasc_unity(fasc)  # CMakeLists.txt, FASC_UNITY
