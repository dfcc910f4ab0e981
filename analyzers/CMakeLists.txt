# Streaming analyses over WorldFrames, the SQLite store and the reports (tables, decision
# rows). No Qt, no protobuf types in the public headers.
skillscope_library(analyzers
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
  report/decision_format.cpp
  report/escape.cpp
  report/stats_format.cpp
  report/table_format.cpp
  store/content_hash.cpp
  store/database.cpp
  store/run_reader.cpp
  store/run_writer.cpp
  store/stats_query.cpp
  table1.cpp
  PRIVATE_HEADERS store/content_hash.h store/schema.h)
find_package(SQLite3 REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# The analyzers link the engine up to the skills; not the simulator (nor Box2D).
target_link_libraries(skillscope_analyzers PUBLIC skillscope::skills skillscope::world
                                                  skillscope::common SQLite::SQLite3
                                           PRIVATE nlohmann_json::nlohmann_json PkgConfig::XXHASH)
add_subdirectory(replay)
add_subdirectory(live)
add_subdirectory(compare)
add_subdirectory(html_report)
add_subdirectory(fit_play)
