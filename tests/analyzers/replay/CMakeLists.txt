# One test executable for skillscope::replay (Qt-free).
add_executable(replay_tests
  bookmarks_test.cpp
  clip_export_test.cpp
  event_query_test.cpp
  frame_cache_test.cpp
  lanes_test.cpp
  panel_fixture.cpp
  panels_db_test.cpp
  playlist_test.cpp
  plot_series_test.cpp
  replay_formats_test.cpp
  replay_session_test.cpp
  replay_test_support.cpp
  variant_lanes_test.cpp
  variant_run_test.cpp)
target_link_libraries(replay_tests PRIVATE skillscope::replay skillscope::test_support GTest::gtest_main)
target_compile_definitions(replay_tests PRIVATE SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(replay_tests)
include(GoogleTest)
gtest_discover_tests(replay_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS replay_tests)
