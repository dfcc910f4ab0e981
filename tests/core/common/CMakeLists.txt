skillscope_test_executable(common_tests skillscope::common time_test.cpp declared_ranges_test.cpp)
target_link_libraries(common_tests PRIVATE skillscope::proto)
