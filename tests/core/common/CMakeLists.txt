skillscope_test_executable(common_tests skillscope::common time_test.cpp)
