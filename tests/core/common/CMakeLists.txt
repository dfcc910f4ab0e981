target_sources(core_tests PRIVATE time_test.cpp)
