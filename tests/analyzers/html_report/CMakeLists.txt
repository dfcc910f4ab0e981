# One test executable for skillscope::html_report (Qt-free); the browser test runs Debian's
# chromium headless when it is installed and skips otherwise.
add_executable(html_report_tests browser_test.cpp html_page_test.cpp report_fixture.cpp)
target_link_libraries(html_report_tests PRIVATE skillscope::html_report skillscope::test_support
                                                GTest::gtest_main)
target_compile_definitions(html_report_tests PRIVATE SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(html_report_tests)
include(GoogleTest)
gtest_discover_tests(html_report_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS html_report_tests)
