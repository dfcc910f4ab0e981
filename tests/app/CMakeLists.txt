# Runs the real `skillscope` binary on logs the tests build.
add_executable(app_tests cli_analysis_commands_test.cpp cli_checks_test.cpp cli_database_processes_test.cpp cli_decisions_test.cpp cli_frames_test.cpp
  cli_log_commands_test.cpp cli_sim_test.cpp)
target_link_libraries(app_tests PRIVATE skillscope::analyzers skillscope::test_support GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(app_tests PRIVATE SKILLSCOPE_BIN="$<TARGET_FILE:skillscope>"
  SKILLSCOPE_SHARED_DATA="${SKILLSCOPE_SHARED_DATA_DIR}")
add_dependencies(app_tests skillscope)
skillscope_warnings(app_tests)
include(GoogleTest)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
