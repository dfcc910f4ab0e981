# Streaming analyses over WorldFrames. No Qt, no protobuf types in the public headers.
add_library(skillscope_analyzers STATIC
  config_from_proto.cpp
  episode_tracker.cpp
  events.cpp
  field_sides.cpp
  kick_detector.cpp
  log_analysis.cpp
  match_analyzer.cpp
  pass_tracker.cpp
  possession.cpp
  skill_replay.cpp
  threat_tracker.cpp
  report/stats_format.cpp
  store/content_hash.cpp
  store/database.cpp
  store/run_reader.cpp
  store/run_writer.cpp
  store/stats_query.cpp)
add_library(skillscope::analyzers ALIAS skillscope_analyzers)
target_include_directories(skillscope_analyzers PUBLIC ${PROJECT_SOURCE_DIR})
find_package(SQLite3 REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
target_link_libraries(skillscope_analyzers PUBLIC skillscope::core SQLite::SQLite3
                                           PRIVATE nlohmann_json::nlohmann_json PkgConfig::XXHASH)
skillscope_warnings(skillscope_analyzers)
add_subdirectory(replay)
