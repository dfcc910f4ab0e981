# E(pt), P, A, the SDA (Algorithm 1), the four skills, the RRT, the config file, decision runs.
skillscope_library(skills
  align_skill.cpp
  alignment.cpp
  ball_carrier.cpp
  config_io.cpp
  decision_run.cpp
  dribble_move.cpp
  dribble_rotate.cpp
  pass_evaluation.cpp
  rng.cpp
  rrt.cpp
  sda.cpp
  skill.cpp
  skills_config.cpp
  target.cpp)
target_link_libraries(skillscope_skills PUBLIC skillscope::world skillscope::motion
                      skillscope::common skillscope::proto Threads::Threads)
