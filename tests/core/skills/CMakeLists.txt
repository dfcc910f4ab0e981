skillscope_test_executable(skills_tests skillscope::skills
  alignment_test.cpp
  config_test.cpp
  ball_carrier_test.cpp
  decision_run_test.cpp
  determinism_test.cpp
  dribble_move_test.cpp
  pass_evaluation_test.cpp
  rrt_test.cpp
  sda_test.cpp
  skills_test.cpp
  target_test.cpp)
