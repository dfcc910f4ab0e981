target_sources(skillscope_core PRIVATE angles.cpp result.cpp splitmix.cpp)
