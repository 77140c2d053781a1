# The hand-written workstation search (bench/run's handwritten workload).
add_executable(fasc_workstation handwritten.cpp)
target_link_libraries(fasc_workstation PRIVATE fas_compiler fasc_warnings)
