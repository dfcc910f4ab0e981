target_sources(skillscope_core PRIVATE ball_model.cpp trajectory.cpp)
