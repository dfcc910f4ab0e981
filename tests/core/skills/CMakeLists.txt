target_sources(core_tests PRIVATE
  alignment_test.cpp
  config_test.cpp
  decision_run_test.cpp
  determinism_test.cpp
  dribble_move_test.cpp
  pass_evaluation_test.cpp
  rrt_test.cpp
  sda_test.cpp
  skills_test.cpp
  target_test.cpp)
