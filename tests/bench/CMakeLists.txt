# Benchmarks: built with the project, run by hand (not by ctest). Each prints its figures.
add_executable(make_synthetic_log make_synthetic_log.cpp)
target_link_libraries(make_synthetic_log PRIVATE skillscope::test_support CLI11::CLI11)

add_executable(log_read_bench log_read_bench.cpp)
target_link_libraries(log_read_bench PRIVATE skillscope::test_support CLI11::CLI11)
foreach(t make_synthetic_log log_read_bench)
  skillscope_warnings(${t})
endforeach()

add_executable(analyze_bench analyze_bench.cpp)
target_link_libraries(analyze_bench PRIVATE skillscope::analyzers skillscope::test_support CLI11::CLI11)
skillscope_warnings(analyze_bench)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE skillscope::core)
skillscope_warnings(sim_bench)

add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE skillscope::core skillscope::test_support)
skillscope_warnings(world_bench)
