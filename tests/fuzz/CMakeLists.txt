# The libFuzzer targets (FASC_FUZZ=ON, clang): tests/fuzz/run TARGET SECONDS builds and runs one.
foreach(t front_end fasb serve)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE fas_compiler)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_serve PRIVATE fasc_serve nlohmann_json::nlohmann_json)
