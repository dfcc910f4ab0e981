target_sources(core_tests PRIVATE
  fusion_accuracy_test.cpp
  fusion_robustness_test.cpp
  kalman_filters_test.cpp
  world_frame_test.cpp
  proto_translation_test.cpp
  referee_tracker_test.cpp
  world_stream_test.cpp
  world_segments_test.cpp
  world_test_util.cpp)
target_sources(core_tests PRIVATE grsim_recording_test.cpp)
target_compile_definitions(core_tests PRIVATE SKILLSCOPE_SHARED_DATA_DIR="${SKILLSCOPE_SHARED_DATA_DIR}")
