# The churn benchmark (bench/run's churn workload): a host of the embedding API.
add_executable(fasc_churn churn.cpp)
target_link_libraries(fasc_churn PRIVATE fas_runtime_internal fasc_warnings)
