# Geometry, referee state, vision fusion, the protobuf-to-domain translation, WorldFrame.
skillscope_library(world
  ball_smoother.cpp
  ball_tracker.cpp
  field_geometry.cpp
  field_sides.cpp
  fusion_config_io.cpp
  kalman_filters.cpp
  proto_translation.cpp
  referee_state.cpp
  referee_tracker.cpp
  robot_tracker.cpp
  vision_fusion.cpp
  world_builder.cpp
  detection_checks.cpp
  world_frame.cpp
  world_options.cpp
  world_stream.cpp)
target_link_libraries(skillscope_world PUBLIC skillscope::log skillscope::common skillscope::proto
                      Eigen3::Eigen)
