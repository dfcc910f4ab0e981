# One test executable for skillscope::compare (Qt-free).
add_executable(compare_tests
  compare_report_test.cpp
  compare_run_test.cpp
  comparison_reader_test.cpp
  comparison_store_test.cpp
  divergence_test.cpp
  frame_fanout_test.cpp
  observational_test.cpp
  rollout_report_test.cpp
  shared_targets_test.cpp
  target_groups_test.cpp
  variants_test.cpp
  wilson_test.cpp)
target_link_libraries(compare_tests PRIVATE skillscope::compare skillscope::test_support GTest::gtest_main
                                            nlohmann_json::nlohmann_json)
target_compile_definitions(compare_tests PRIVATE SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(compare_tests)
include(GoogleTest)
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS compare_tests)

# skillscope::compare_rollouts (the part of compare that links the simulator).
add_executable(compare_rollouts_tests rollouts/span_rollouts_test.cpp)
target_link_libraries(compare_rollouts_tests PRIVATE skillscope::compare_rollouts skillscope::test_support
                                                     GTest::gtest_main)
target_compile_definitions(compare_rollouts_tests PRIVATE SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(compare_rollouts_tests)
gtest_discover_tests(compare_rollouts_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS compare_rollouts_tests)
