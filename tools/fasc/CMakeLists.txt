add_executable(fasc main.cpp check_command.cpp compile_command.cpp graph_command.cpp interrupt.cpp option_checks.cpp
                    output_file.cpp rule_set_input.cpp run_command.cpp serve_command.cpp serve_protocol.cpp simulate_command.cpp)
target_link_libraries(fasc PRIVATE fas_compiler CLI11::CLI11 nlohmann_json::nlohmann_json fasc_warnings)
target_compile_definitions(fasc PRIVATE FASC_STDLIB_DIR="${PROJECT_SOURCE_DIR}/stdlib")
set_target_properties(fasc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_executable(fas::fasc ALIAS fasc)
