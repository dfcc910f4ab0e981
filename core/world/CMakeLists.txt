target_sources(skillscope_core PRIVATE
  ball_tracker.cpp
  field_geometry.cpp
  kalman_filters.cpp
  proto_translation.cpp
  referee_state.cpp
  referee_tracker.cpp
  robot_tracker.cpp
  vision_fusion.cpp
  world_builder.cpp
  world_frame.cpp
  world_options.cpp
  world_stream.cpp)
