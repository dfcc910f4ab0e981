target_sources(core_tests PRIVATE
  ball_physics_test.cpp
  dribbler_test.cpp
  robot_motion_test.cpp)
