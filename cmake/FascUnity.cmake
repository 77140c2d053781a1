# FASC_UNITY=ON (the default): the command line's and the unit tests' sources are compiled in
# batches of ten, each batch one compiler run (CMake's unity build). Each of their files includes
# CLI11 or doctest, whose headers cost more to compile than the files themselves (CLI11's
# validators are objects each file constructs): a clean build of fasc takes 41 s against 153 s,
# of the unit tests about a third of the time. The libraries stay a file a run. A name two files
# of one batch define alike is an error; turn this off (-DFASC_UNITY=OFF) to rebuild one file at
# a time while working on these targets.
option(FASC_UNITY "Compile the command line's and the tests' sources in batches" ON)
function(fasc_unity target)
  if(FASC_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 10)
  endif()
endfunction()
