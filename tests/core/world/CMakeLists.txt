skillscope_test_executable(world_tests skillscope::world
  fusion_accuracy_test.cpp
  fusion_robustness_test.cpp
  kalman_filters_test.cpp
  world_frame_test.cpp
  proto_translation_test.cpp
  referee_tracker_test.cpp
  world_stream_test.cpp
  wire_enums_test.cpp
  fusion_config_io_test.cpp
  grsim_recording_test.cpp
  world_segments_test.cpp
  detection_checks_test.cpp
  ball_smoother_test.cpp)
target_compile_definitions(world_tests PRIVATE SKILLSCOPE_SHARED_DATA_DIR="${SKILLSCOPE_SHARED_DATA_DIR}")
target_link_libraries(world_tests PRIVATE ZLIB::ZLIB)
