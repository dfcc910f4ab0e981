# One test executable for skillscope::analyzers.
add_executable(analyzers_tests
  kick_detector_test.cpp
  match_analyzer_test.cpp
  possession_test.cpp
  store/store_test.cpp)
target_link_libraries(analyzers_tests PRIVATE skillscope::analyzers skillscope::test_support GTest::gtest_main)
skillscope_warnings(analyzers_tests)
include(GoogleTest)
gtest_discover_tests(analyzers_tests DISCOVERY_TIMEOUT 60)
