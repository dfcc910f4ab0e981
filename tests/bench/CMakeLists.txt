# Benchmarks: built with SKILLSCOPE_BUILD_BENCH, run by hand (not by ctest).
add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE skillscope::core skillscope::test_support)
skillscope_warnings(world_bench)
