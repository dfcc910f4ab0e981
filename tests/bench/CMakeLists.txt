# Benchmarks: built with SKILLSCOPE_BUILD_BENCH, run by hand (not by ctest).
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE skillscope::core)
skillscope_warnings(sim_bench)
