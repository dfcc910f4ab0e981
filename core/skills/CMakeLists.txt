target_sources(skillscope_core PRIVATE
  align_skill.cpp
  alignment.cpp
  config_io.cpp
  decision_format.cpp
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
