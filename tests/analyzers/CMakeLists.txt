# One test executable for skillscope::analyzers.
add_executable(analyzers_tests
  config_from_proto_test.cpp
  grsim_accuracy_test.cpp
  kick_detector_test.cpp
  match_analyzer_test.cpp
  field_sides_test.cpp
  frame_ring_test.cpp
  possession_test.cpp
  threat_tracker_test.cpp
  report/decision_output_test.cpp
  report/escape_test.cpp
  sim_accuracy_test.cpp
  skill_model_test.cpp
  store/store_safety_test.cpp
  store/store_test.cpp
  table1_test.cpp
  missing_fields_test.cpp
  game_stages_test.cpp)
target_link_libraries(analyzers_tests PRIVATE skillscope::analyzers skillscope::test_support GTest::gtest_main)
target_link_libraries(analyzers_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(analyzers_tests PRIVATE SKILLSCOPE_SHARED_DATA="${SKILLSCOPE_SHARED_DATA_DIR}"
                                                  SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(analyzers_tests)
include(GoogleTest)
gtest_discover_tests(analyzers_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS analyzers_tests)
add_subdirectory(replay)
add_subdirectory(compare)
add_subdirectory(html_report)
add_subdirectory(live)
add_subdirectory(fit_play)
