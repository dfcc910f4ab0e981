# One test executable for skillscope::ui: real widgets on Qt's offscreen platform.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(ui_tests
  event_table_model_test.cpp
  events_filters_test.cpp
  field_view_test.cpp
  layout_test.cpp
  live_window_test.cpp
  main_window_test.cpp
  overlays_test.cpp
  panels_test.cpp
  screenshot_test.cpp
  timeline_range_test.cpp
  ui_test_main.cpp
  variant_view_test.cpp
  ../analyzers/replay/panel_fixture.cpp
  ../analyzers/replay/replay_test_support.cpp)
target_link_libraries(ui_tests PRIVATE skillscope::ui skillscope::test_support Qt6::Test GTest::gtest)
target_compile_definitions(ui_tests PRIVATE SKILLSCOPE_SAMPLE_LOGS="${PROJECT_SOURCE_DIR}/sample_logs")
skillscope_warnings(ui_tests)
include(GoogleTest)
gtest_discover_tests(ui_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS ui_tests)
