# Runs one golden case: `fasc ARGS` in the case's folder, its exit status, stdout and stderr
# compared with CASE.out. With FASC_UPDATE_GOLDEN=1 in the environment it rewrites CASE.out
# instead; a plain run never writes anything.
#   cmake -DFASC=... -DDIR=... -DARGS=... -DEXPECTED=... -P run_golden.cmake
separate_arguments(args UNIX_COMMAND "${ARGS}")
execute_process(
  COMMAND ${FASC} ${args}
  WORKING_DIRECTORY ${DIR}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
set(actual "$ fasc ${ARGS}\n[exit ${status}]\n--- stdout\n${out}--- stderr\n${err}")

if("$ENV{FASC_UPDATE_GOLDEN}" STREQUAL "1")
  file(WRITE ${EXPECTED} "${actual}")
  message(STATUS "updated ${EXPECTED}")
  return()
endif()
if(NOT EXISTS ${EXPECTED})
  message(FATAL_ERROR "no expected output ${EXPECTED} (write it with FASC_UPDATE_GOLDEN=1)")
endif()
file(READ ${EXPECTED} expected)
if(NOT actual STREQUAL expected)
  string(RANDOM LENGTH 8 tag)
  set(actual_file ${CMAKE_CURRENT_BINARY_DIR}/golden-actual-${tag}.out)
  file(WRITE ${actual_file} "${actual}")
  execute_process(COMMAND diff -u ${EXPECTED} ${actual_file})
  message(FATAL_ERROR "output differs from ${EXPECTED}")
endif()
