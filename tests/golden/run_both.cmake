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

# Compiles the sources to `target` (a .fasb, or with --native a module).
function(compile_to target)
  execute_process(COMMAND ${FASC} compile ${files} ${ARGN} -o ${target} WORKING_DIRECTORY ${DIR} RESULT_VARIABLE status
                  ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "fasc compile ${FILE} ${ARGN} -o ${target} failed: ${err}")
  endif()
endfunction()

# Fails, with the diff, unless the runs `a` and `b` (named by what_a and what_b) printed the same.
function(compare a what_a b what_b stem)
  if(NOT a STREQUAL b)
    file(WRITE ${stem}.${what_a}.out "${a}")
    file(WRITE ${stem}.${what_b}.out "${b}")
    execute_process(COMMAND diff -u ${stem}.${what_a}.out ${stem}.${what_b}.out)
    message(FATAL_ERROR "running ${FILE} from ${what_a} and from ${what_b} differ")
  endif()
endfunction()

run_fasc(from_source run ${files} ${args})
set(fasb ${WORK}/golden-run-${EXPECTED_NAME}.fasb)
compile_to(${fasb})
run_fasc(from_fasb run ${fasb} ${args})
compare("${from_source}" source "${from_fasb}" fasb ${fasb})

# The native back end: the same run, line for line (docs/native.md); the file run is named FILE in both.
set(module ${WORK}/golden-run-${EXPECTED_NAME}.so)
compile_to(${module} --native)
run_fasc(from_module run ${module} ${args})
string(REPLACE "${fasb}" "FILE" from_fasb_named "${from_fasb}")
string(REPLACE "${module}" "FILE" from_module_named "${from_module}")
compare("${from_fasb_named}" fasb "${from_module_named}" native ${module})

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
