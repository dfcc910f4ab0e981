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
  skill_model.cpp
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
  PRIVATE_HEADERS skill_model_data.h store/content_hash.h store/schema.h)
find_package(SQLite3 REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# The analyzers link the engine up to the skills; not the simulator (nor Box2D).
target_link_libraries(skillscope_analyzers PUBLIC skillscope::skills skillscope::world
                                                  skillscope::common SQLite::SQLite3
                                           PRIVATE nlohmann_json::nlohmann_json PkgConfig::XXHASH)
# The observed-skill model is data (scripts/train-skill-model.py writes it): its JSON text
# is embedded as a string, read by analyzers/skill_model.cpp.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/models/observed_skill.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/models/observed_skill.json SKILL_MODEL_JSON)
configure_file(models/skill_model_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/skill_model_data.cpp
               @ONLY)
target_sources(skillscope_analyzers PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/skill_model_data.cpp)
add_subdirectory(replay)
add_subdirectory(live)
add_subdirectory(compare)
add_subdirectory(html_report)
add_subdirectory(fit_play)
