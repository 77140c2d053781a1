# Unit tests (doctest, mirroring the source tree) and golden tests (fasc run on files, its
# output compared with the expected file beside each case).

add_executable(fasc_unit_tests
  unit/main.cpp
  unit/andor/check_graph_test.cpp
  unit/api/session_test.cpp
  unit/runtime/native/native_differential_test.cpp
  unit/runtime/native/native_support_test.cpp
  unit/runtime/native/native_threads_test.cpp
  unit/runtime/native/native_walk_test.cpp
  unit/diag/diagnostic_kinds_test.cpp
  unit/diag/render_test.cpp
  unit/examples/cell_throughput_test.cpp
  unit/examples/manners_test.cpp
  unit/examples/waltz_test.cpp
  unit/examples/two_robot_cell_test.cpp
  unit/examples/workstation_test.cpp
  unit/instance/instance_facts_test.cpp
  unit/load/load_test.cpp
  unit/parse/fact_scanner_test.cpp
  unit/parse/parse_test.cpp
  unit/runtime/base/distribution_test.cpp
  unit/runtime/base/fact_list_test.cpp
  unit/runtime/base/hash_test.cpp
  unit/runtime/base/time_test.cpp
  unit/runtime/base/value_test.cpp
  unit/rete/build_network_test.cpp
  unit/runtime/agenda/agenda_test.cpp
  unit/runtime/andor/solution_trees_test.cpp
  unit/runtime/explain/explain_test.cpp
  unit/format/format_test.cpp
  unit/runtime/artifact/fasb_test.cpp
  unit/runtime/engine/fact_counter_test.cpp
  unit/runtime/engine/session_test.cpp
  unit/runtime/match/differential_test.cpp
  unit/runtime/match/join_index_test.cpp
  unit/runtime/search/estimator_test.cpp
  unit/runtime/search/ida_star_test.cpp
  unit/runtime/search/parallel_test.cpp
  unit/runtime/search/transposition_table_test.cpp
  unit/runtime/base/node_pool_test.cpp
  unit/runtime/match/working_memory_test.cpp
  unit/sema/check_test.cpp
  unit/sema/shape_index_test.cpp
  unit/test_support.cpp)
target_link_libraries(fasc_unit_tests PRIVATE fas_compiler doctest::doctest fasc_warnings ${CMAKE_DL_LIBS})
target_include_directories(fasc_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
# Batches of test files compiled as one (FASC_UNITY, CMakeLists.txt); doctest's main apart.
fasc_unity(fasc_unit_tests)
set_source_files_properties(unit/main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The native support headers under the names a module's sources include them by (runtime/'s
# copies; a copy of the runtime's join index among them: apart from the files that include the
# runtime's own).
set_source_files_properties(unit/runtime/native/native_support_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            INCLUDE_DIRECTORIES ${FASC_NATIVE_SUPPORT_INCLUDE})
target_compile_definitions(fasc_unit_tests PRIVATE
  FASC_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  FASC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(doctest)
# The native back end's modules go in the build tree's cache, not the user's (docs/native.md).
set(FASC_TEST_CACHE ${CMAKE_BINARY_DIR}/native-cache)
doctest_discover_tests(fasc_unit_tests PROPERTIES ENVIRONMENT FASC_CACHE_DIR=${FASC_TEST_CACHE})

# Golden cases. A case file's first line may say `// fasc: ARGS`; else the command is
# `check FILE`. The expected output is the case's name with .out.
set(golden_runner ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)
function(fasc_golden name dir args expected)
  add_test(NAME golden/${name}
           COMMAND ${CMAKE_COMMAND} -DFASC=$<TARGET_FILE:fasc> -DDIR=${dir} "-DARGS=${args}"
                   -DEXPECTED=${expected} -P ${golden_runner})
endfunction()

file(GLOB diag_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/golden/diagnostics/*.fas
     ${CMAKE_CURRENT_SOURCE_DIR}/golden/diagnostics/*.aog)
foreach(case ${diag_cases})
  get_filename_component(name ${case} NAME_WE)
  get_filename_component(file ${case} NAME)
  file(STRINGS ${case} first LIMIT_COUNT 1)
  if(first MATCHES "^// fasc: (.*)$")
    set(args "${CMAKE_MATCH_1}")
  else()
    set(args "check ${file}")
  endif()
  fasc_golden(diagnostics/${name} ${CMAKE_CURRENT_SOURCE_DIR}/golden/diagnostics "${args}"
              ${CMAKE_CURRENT_SOURCE_DIR}/golden/diagnostics/${name}.out)
endforeach()

# The examples: checked, and their dumps, run from the repository root so paths are stable.
set(dumps ${CMAKE_CURRENT_SOURCE_DIR}/golden/dumps)
fasc_golden(dumps/base-cylinder.check ${PROJECT_SOURCE_DIR}
            "check examples/base-cylinder/base_cylinder.fas" ${dumps}/base-cylinder.check.out)
fasc_golden(dumps/base-cylinder.ast ${PROJECT_SOURCE_DIR}
            "compile examples/base-cylinder/base_cylinder.fas --dump=ast" ${dumps}/base-cylinder.ast.out)
fasc_golden(dumps/base-cylinder.checked ${PROJECT_SOURCE_DIR}
            "compile examples/base-cylinder/base_cylinder.fas --dump=checked" ${dumps}/base-cylinder.checked.out)
fasc_golden(dumps/base-cylinder.ir ${PROJECT_SOURCE_DIR}
            "compile examples/base-cylinder/base_cylinder.fas --dump=ir" ${dumps}/base-cylinder.ir.out)
fasc_golden(dumps/base-cylinder.rete ${PROJECT_SOURCE_DIR}
            "compile examples/base-cylinder/base_cylinder.fas --dump=rete" ${dumps}/base-cylinder.rete.out)
fasc_golden(dumps/language-tour.ir ${PROJECT_SOURCE_DIR}
            "compile tests/golden/dumps/language_tour.fas --dump=ir" ${dumps}/language-tour.ir.out)
fasc_golden(dumps/language-tour.rete ${PROJECT_SOURCE_DIR}
            "compile tests/golden/dumps/language_tour.fas --dump=rete" ${dumps}/language-tour.rete.out)
fasc_golden(dumps/flashlight.check ${PROJECT_SOURCE_DIR}
            "check examples/flashlight/flashlight.aog" ${dumps}/flashlight.check.out)
fasc_golden(dumps/flashlight.ast ${PROJECT_SOURCE_DIR}
            "compile examples/flashlight/flashlight.aog --dump=ast" ${dumps}/flashlight.ast.out)
fasc_golden(dumps/flashlight.checked ${PROJECT_SOURCE_DIR}
            "compile examples/flashlight/flashlight.aog --dump=checked" ${dumps}/flashlight.checked.out)
fasc_golden(dumps/language-tour.checked ${PROJECT_SOURCE_DIR}
            "compile tests/golden/dumps/language_tour.fas --dump=checked" ${dumps}/language-tour.checked.out)
fasc_golden(dumps/language-tour.ast ${PROJECT_SOURCE_DIR}
            "compile tests/golden/dumps/language_tour.fas --dump=ast" ${dumps}/language-tour.ast.out)

fasc_golden(graph/flashlight ${PROJECT_SOURCE_DIR}
            "graph examples/flashlight/flashlight.aog --trees --sequences" ${CMAKE_CURRENT_SOURCE_DIR}/golden/graph/flashlight.out)
fasc_golden(graph/flashlight.json ${PROJECT_SOURCE_DIR}
            "graph examples/flashlight/flashlight.aog --json" ${CMAKE_CURRENT_SOURCE_DIR}/golden/graph/flashlight.json.out)
fasc_golden(graph/flashlight.sequence ${PROJECT_SOURCE_DIR}
            "graph examples/flashlight/flashlight.aog --sequence h13,h7,h4" ${CMAKE_CURRENT_SOURCE_DIR}/golden/graph/flashlight.sequence.out)
fasc_golden(graph/flashlight.precedence ${PROJECT_SOURCE_DIR}
            "graph examples/flashlight/flashlight.aog --only h13,h7,h11,h5,h4 --sequences" ${CMAKE_CURRENT_SOURCE_DIR}/golden/graph/flashlight.precedence.out)
fasc_golden(graph/flashlight.by-path ${PROJECT_SOURCE_DIR}
            "graph examples/flashlight/flashlight.aog --by path --trees" ${CMAKE_CURRENT_SOURCE_DIR}/golden/graph/flashlight.by-path.out)
fasc_golden(graph/bad-sequence ${PROJECT_SOURCE_DIR}
            "graph examples/flashlight/flashlight.aog --sequence h7,h13,h4" ${CMAKE_CURRENT_SOURCE_DIR}/golden/graph/bad-sequence.out)

# The command line's own contract: usage errors exit 2, --help and --version 0.
fasc_golden(cli/no-arguments ${PROJECT_SOURCE_DIR} "" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/no-arguments.out)
fasc_golden(cli/unknown-option ${PROJECT_SOURCE_DIR} "check --frobnicate x.fas" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/unknown-option.out)
fasc_golden(cli/bad-dump ${PROJECT_SOURCE_DIR} "compile --dump=tokens examples/base-cylinder/base_cylinder.fas" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/bad-dump.out)
fasc_golden(cli/plan-without-goal ${PROJECT_SOURCE_DIR} "run examples/cell-throughput/cell.fas examples/cell-throughput/data/cell_2_3.fas" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/plan-without-goal.out)
fasc_golden(cli/syntax-keyword-names ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli "check keyword_names.fas" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/syntax-keyword-names.out)
fasc_golden(cli/check-facts ${PROJECT_SOURCE_DIR} "check examples/workstation/workstation.fas --facts examples/workstation/orders/SHRC.fas" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/check-facts.out)
fasc_golden(cli/graph-error-no-follow-on ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli "check bad_graph_rules.fas" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/graph-error-no-follow-on.out)
fasc_golden(cli/no-heuristic-suggested ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli "check no_heuristic_suggested.fas" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/no-heuristic-suggested.out)
fasc_golden(cli/version ${PROJECT_SOURCE_DIR} "--version" ${CMAKE_CURRENT_SOURCE_DIR}/golden/cli/version.out)

# Explain (issue 16): why rules are or are not enabled, on the shipped examples and on a case
# with each reason; and what a plan that finds no schedule says (below, with the runs).
set(explain ${CMAKE_CURRENT_SOURCE_DIR}/golden/explain)
fasc_golden(explain/base-cylinder ${PROJECT_SOURCE_DIR} "explain examples/base-cylinder/base_cylinder.fas" ${explain}/base-cylinder.out)
fasc_golden(explain/base-cylinder-after-2 ${PROJECT_SOURCE_DIR} "explain examples/base-cylinder/base_cylinder.fas --after 2" ${explain}/base-cylinder-after-2.out)
fasc_golden(explain/two-robot-cell ${PROJECT_SOURCE_DIR} "explain examples/two-robot-cell/instances/flashlight.fas" ${explain}/two-robot-cell.out)
fasc_golden(explain/workstation-at-2 ${PROJECT_SOURCE_DIR} "explain examples/workstation/workstation.fas --facts examples/workstation/orders/SHRC.fas --at 2" ${explain}/workstation-at-2.out)
fasc_golden(explain/plan-after-4 ${PROJECT_SOURCE_DIR} "explain examples/two-robot-cell/instances/flashlight.fas --schedule tests/golden/replay/flashlight-plan.json --after 4 --rule assemble --rule load" ${explain}/plan-after-4.out)
fasc_golden(explain/closest ${PROJECT_SOURCE_DIR} "explain tests/golden/explain/closest.fas" ${explain}/closest.out)
fasc_golden(explain/closest.json ${PROJECT_SOURCE_DIR} "explain tests/golden/explain/closest.fas --json --rule take" ${explain}/closest.json.out)
fasc_golden(explain/unknown-rule ${PROJECT_SOURCE_DIR} "explain tests/golden/explain/closest.fas --rule nosuch" ${explain}/unknown-rule.out)

# Replay (issue 16): a plan's own JSON replayed, and schedules that fail each way.
foreach(c flashlight-plan forgot-retrieve wrong-action time-goes-back goal-unmet not-json unknown-rule)
  fasc_golden(replay/${c} ${PROJECT_SOURCE_DIR}
              "replay examples/two-robot-cell/instances/flashlight.fas --schedule tests/golden/replay/${c}.json"
              ${CMAKE_CURRENT_SOURCE_DIR}/golden/replay/${c}.out)
endforeach()

# Runs: each from source and from its compiled .fasb (identical output required), against the
# expected trace in golden/runs/.
set(runs ${CMAKE_CURRENT_SOURCE_DIR}/golden/runs)
function(fasc_golden_run name file args)
  add_test(NAME golden/runs/${name}
           COMMAND ${CMAKE_COMMAND} -DFASC=$<TARGET_FILE:fasc> -DDIR=${PROJECT_SOURCE_DIR} -DFILE=${file}
                   "-DARGS=${args}" -DEXPECTED=${runs}/${name}.out -DEXPECTED_NAME=${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_both.cmake)
endfunction()
fasc_golden_run(base-cylinder examples/base-cylinder/base_cylinder.fas "--mode chain --final-facts")
fasc_golden_run(base-cylinder.matches examples/base-cylinder/base_cylinder.fas "--mode chain --trace=matches")
fasc_golden_run(base-cylinder.all-facts examples/base-cylinder/base_cylinder.fas "--mode chain --trace=none --all-facts")
fasc_golden_run(base-cylinder.json examples/base-cylinder/base_cylinder.fas "--mode chain --json --trace=matches --final-facts")
fasc_golden_run(language-tour tests/golden/dumps/language_tour.fas "--mode chain --max-firings 12 --final-facts")
fasc_golden_run(manners-8 "examples/manners/manners.fas examples/manners/data/manners_8.fas" "--mode chain --final-facts")
fasc_golden_run(base-cylinder.plan examples/base-cylinder/base_cylinder.fas "--mode plan")
# No schedule (exit 5), explained: nothing enabled at the start (the arrivals not given), a
# rule lacking its delay lookup at the deepest state (the JSON: tests/modeller).
fasc_golden_run(no-schedule-no-facts examples/workstation/workstation.fas "")
fasc_golden_run(no-schedule-missing-time tests/golden/explain/missing_time.fas "")
fasc_golden_run(workstation-SHRC "examples/workstation/workstation.fas examples/workstation/orders/SHRC.fas" "--mode plan")
fasc_golden_run(two-robot-cell-flashlight examples/two-robot-cell/instances/flashlight.fas "")
fasc_golden_run(waltz-1 "examples/waltz/waltz.fas examples/waltz/data/waltz_1.fas" "--mode chain --final-facts")
fasc_golden_run(waltz-1.actions "examples/waltz/waltz.fas examples/waltz/data/waltz_1.fas" "--mode chain --trace=actions")
fasc_golden_run(manners-8.none "examples/manners/manners.fas examples/manners/data/manners_8.fas" "--mode chain --trace=none")
fasc_golden_run(cell-2-3 "examples/cell-throughput/cell.fas examples/cell-throughput/data/cell_2_3.fas" "--mode chain --final-facts")

# The benchmarks' quick mode: the smallest case of each workload with its result checks (the
# same makespan and node counts from both matchers, the proven optimum). It asserts no time.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME bench/quick
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/run --quick --fasc $<TARGET_FILE:fasc>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)

# Scripts of cases run on the real binary (tests/script_cases.py): one ctest test a case, named
# PREFIX/case; the case list is read at configure time and again when the script changes.
function(fasc_script_cases prefix script)
  execute_process(COMMAND ${Python3_EXECUTABLE} ${script} --list OUTPUT_VARIABLE cases OUTPUT_STRIP_TRAILING_WHITESPACE)
  foreach(c ${cases})
    add_test(NAME ${prefix}/${c}
             COMMAND ${Python3_EXECUTABLE} ${script} --fasc $<TARGET_FILE:fasc> --sanitized ${FASC_SANITIZE} --case ${c})
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${script} ${CMAKE_CURRENT_SOURCE_DIR}/script_cases.py)
endfunction()

# Reliability: bad inputs, budgets, signals, outputs.
fasc_script_cases(reliability ${CMAKE_CURRENT_SOURCE_DIR}/reliability/run.py)
# The simulator: determinism, feasibility, scenario errors, the pictures.
fasc_script_cases(sim ${CMAKE_CURRENT_SOURCE_DIR}/sim/run.py)
# fasc serve, driven by a Python host through the two-robot cell, checked against fasc simulate.
fasc_script_cases(serve ${CMAKE_CURRENT_SOURCE_DIR}/serve/run.py)
# The JSON outputs' one shape (docs/json.md).
fasc_script_cases(json ${CMAKE_CURRENT_SOURCE_DIR}/json/run.py)
# The installed package: examples/embed and a compiling host built on it, pkg-config, the headers.
fasc_script_cases(embed ${CMAKE_CURRENT_SOURCE_DIR}/embed/run.py)
# The search at scale: examples/identical-robots against brute force (the status words, --wait).
fasc_script_cases(scale ${CMAKE_CURRENT_SOURCE_DIR}/scale/run.py)
# The native back end: modules built, cached, run, and refused when foreign or stale.
fasc_script_cases(native ${CMAKE_CURRENT_SOURCE_DIR}/native/run.py)
# The modeller's tools: editor syntax files, fmt, explain, replay, the slow-model warnings.
fasc_script_cases(modeller ${CMAKE_CURRENT_SOURCE_DIR}/modeller/run.py)

# The fuzz targets in this build (tests/fuzz/replay_main.cpp): each runs its seeds (the shipped
# examples and golden cases) and every regression input found by fuzzing, under this build's
# sanitizers. tests/fuzz/run runs them with libFuzzer (clang).
foreach(t front_end fasb serve)
  add_executable(fuzz_replay_${t} fuzz/fuzz_${t}.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay_${t} PRIVATE fas_compiler fasc_warnings)
endforeach()
target_link_libraries(fuzz_replay_serve PRIVATE fasc_serve nlohmann_json::nlohmann_json)
add_test(NAME fuzz/seeds
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run --replay
                 --fasc $<TARGET_FILE:fasc> --front-end $<TARGET_FILE:fuzz_replay_front_end>
                 --fasb $<TARGET_FILE:fuzz_replay_fasb> --serve $<TARGET_FILE:fuzz_replay_serve> --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-seeds)
# With clang there, the plain suite also runs each target under libFuzzer for 10 seconds (its own
# clang build, made once by the first test).
find_program(FASC_CLANGXX clang++)
if(FASC_CLANGXX AND NOT FASC_SANITIZE AND NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  set(fuzz_build ${CMAKE_CURRENT_BINARY_DIR}/fuzz-build)
  # The seeds' .fasb files come from this build's fasc, so the fuzz build makes the targets alone.
  add_test(NAME fuzz/libfuzzer/build COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run --build-only --build ${fuzz_build}
                                             --fasc $<TARGET_FILE:fasc>)
  set_tests_properties(fuzz/libfuzzer/build PROPERTIES FIXTURES_SETUP fuzz_build TIMEOUT 1800)
  foreach(t front_end fasb serve)
    add_test(NAME fuzz/libfuzzer/${t} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run ${t} 10 --build ${fuzz_build}
                                                --fasc $<TARGET_FILE:fasc>)
    set_tests_properties(fuzz/libfuzzer/${t} PROPERTIES FIXTURES_REQUIRED fuzz_build)
  endforeach()
endif()

# Every test here that builds a native module uses the build tree's cache.
get_property(fasc_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${fasc_tests} PROPERTIES ENVIRONMENT FASC_CACHE_DIR=${FASC_TEST_CACHE})
