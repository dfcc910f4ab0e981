target_sources(skillscope_core PRIVATE field_geometry.cpp world_frame.cpp)
