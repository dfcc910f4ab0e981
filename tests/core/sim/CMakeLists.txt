skillscope_test_executable(sim_tests skillscope::sim
  actors_test.cpp
  ball_placement_test.cpp
  ball_physics_test.cpp
  episode_test.cpp
  judging_test.cpp
  match_test.cpp
  match_referee_stream_test.cpp
  team_play_test.cpp
  match_truth_test.cpp
  tables_test.cpp
  recorder_test.cpp
  dribbler_test.cpp
  robot_motion_test.cpp
  rollout_test.cpp
  sim_config_test.cpp
  taker_test.cpp
  team_motion_limits_test.cpp)
