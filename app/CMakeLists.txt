add_executable(skillscope
  main.cpp
  commands/analyze_command.cpp
  commands/checked_config.cpp
  commands/events_command.cpp
  commands/sim_match_command.cpp
  commands/sim_tables_command.cpp
  commands/stats_command.cpp
  commands/config_command.cpp
  commands/cut_command.cpp
  commands/decisions_command.cpp
  commands/frames_command.cpp
  commands/index_command.cpp
  commands/info_command.cpp
  commands/option_checks.cpp
  commands/sim_command.cpp
  commands/sim_run_config.cpp)
target_include_directories(skillscope PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(skillscope PRIVATE skillscope::analyzers skillscope::core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(skillscope PRIVATE SKILLSCOPE_VERSION="${PROJECT_VERSION}")
skillscope_warnings(skillscope)
