target_sources(core_tests PRIVATE ball_model_test.cpp trajectory_test.cpp)
