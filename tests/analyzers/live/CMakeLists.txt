# skillscope::live: the session over a log's records, the player, the loop over loopback.
add_executable(live_tests live_feed_test.cpp live_loopback_test.cpp live_session_test.cpp live_test_util.cpp
               log_player_test.cpp)
target_link_libraries(live_tests PRIVATE skillscope::live skillscope::config
                      skillscope::test_support GTest::gtest_main)
target_compile_definitions(live_tests PRIVATE SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(live_tests)
gtest_discover_tests(live_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS live_tests)
