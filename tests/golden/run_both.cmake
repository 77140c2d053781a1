# Runs `fasc run FILE ARGS` from the sources (FILE: one or more), then compiles them to a .fasb and runs that, then to
# a native module (NAME.so) and runs that: the outputs must be identical, and equal CASE.out (FASC_UPDATE_GOLDEN=1
# rewrites it instead).
#   cmake -DFASC=... -DDIR=... -DFILE=... -DARGS=... -DEXPECTED=... -DWORK=... -P run_both.cmake
separate_arguments(args UNIX_COMMAND "${ARGS}")
separate_arguments(files UNIX_COMMAND "${FILE}")  # the rule file and any data files
function(run_fasc out_var)
  execute_process(COMMAND ${FASC} ${ARGN} WORKING_DIRECTORY ${DIR}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # A plan's seconds and node rate differ from run to run.
  string(REGEX REPLACE "seconds [0-9.]+, [0-9]+ nodes/s" "seconds S, R nodes/s" out "${out}")
  set(${out_var} "[exit ${status}]\n--- stdout\n${out}--- stderr\n${err}" PARENT_SCOPE)
endfunction()

run_fasc(from_source run ${files} ${args})
set(fasb ${WORK}/golden-run-${EXPECTED_NAME}.fasb)
execute_process(COMMAND ${FASC} compile ${files} -o ${fasb} WORKING_DIRECTORY ${DIR} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "fasc compile ${FILE} -o ${fasb} failed")
endif()
run_fasc(from_fasb run ${fasb} ${args})
if(NOT from_source STREQUAL from_fasb)
  file(WRITE ${fasb}.source.out "${from_source}")
  file(WRITE ${fasb}.fasb.out "${from_fasb}")
  execute_process(COMMAND diff -u ${fasb}.source.out ${fasb}.fasb.out)
  message(FATAL_ERROR "running ${FILE} from source and from its .fasb differ")
endif()

# The native back end: the same run, line for line (docs/native.md).
set(module ${WORK}/golden-run-${EXPECTED_NAME}.so)
execute_process(COMMAND ${FASC} compile ${files} --native -o ${module} WORKING_DIRECTORY ${DIR} RESULT_VARIABLE status
                ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "fasc compile ${FILE} --native -o ${module} failed: ${err}")
endif()
run_fasc(from_module run ${module} ${args})
string(REPLACE "${fasb}" "FILE" from_fasb_named "${from_fasb}")
string(REPLACE "${module}" "FILE" from_module_named "${from_module}")
if(NOT from_fasb_named STREQUAL from_module_named)
  file(WRITE ${module}.fasb.out "${from_fasb}")
  file(WRITE ${module}.native.out "${from_module}")
  execute_process(COMMAND diff -u ${module}.fasb.out ${module}.native.out)
  message(FATAL_ERROR "running ${FILE} from its .fasb and from its native module differ")
endif()

set(actual "$ fasc run ${FILE} ${ARGS}  (and from its .fasb, and its native module)\n${from_source}")
if("$ENV{FASC_UPDATE_GOLDEN}" STREQUAL "1")
  file(WRITE ${EXPECTED} "${actual}")
  return()
endif()
file(READ ${EXPECTED} expected)
if(NOT actual STREQUAL expected)
  file(WRITE ${fasb}.actual.out "${actual}")
  execute_process(COMMAND diff -u ${EXPECTED} ${fasb}.actual.out)
  message(FATAL_ERROR "output differs from ${EXPECTED}")
endif()
