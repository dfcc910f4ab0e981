target_sources(skillscope_core PRIVATE result.cpp)
