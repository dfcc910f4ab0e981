# Streaming analyses over WorldFrames. No Qt, no protobuf types in the public headers.
add_library(skillscope_analyzers STATIC
  episode_tracker.cpp
  events.cpp
  field_sides.cpp
  kick_detector.cpp
  match_analyzer.cpp
  pass_tracker.cpp
  possession.cpp)
add_library(skillscope::analyzers ALIAS skillscope_analyzers)
target_include_directories(skillscope_analyzers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skillscope_analyzers PUBLIC skillscope::core)
skillscope_warnings(skillscope_analyzers)
