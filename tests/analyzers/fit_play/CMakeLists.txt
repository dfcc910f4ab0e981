# One test executable for skillscope::fit_play. Its end-to-end test plays a short match in
# the simulator (which the library itself does not link) and reads the part back through
# the project config.
add_executable(fit_play_tests play_fit_test.cpp fit_match_test.cpp)
target_link_libraries(fit_play_tests PRIVATE skillscope::fit_play skillscope::sim skillscope::config
                                             skillscope::test_support GTest::gtest_main)
skillscope_warnings(fit_play_tests)
include(GoogleTest)
gtest_discover_tests(fit_play_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fit_play_tests)
