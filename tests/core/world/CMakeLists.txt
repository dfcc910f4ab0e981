target_sources(core_tests PRIVATE world_frame_test.cpp)
