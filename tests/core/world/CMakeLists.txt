target_sources(core_tests PRIVATE
  fusion_accuracy_test.cpp
  world_test_util.cpp)
