# The `skillscope` command line: main.cpp over the commands library (one file per command),
# which the tests also link (app/commands/sim_table_format.h).
skillscope_library(commands
  commands/analyze_command.cpp
  commands/compare_command.cpp
  commands/log_inputs.cpp
  commands/events_command.cpp
  commands/fit_play_command.cpp
  commands/sim_match_command.cpp
  commands/sim_table_format.cpp
  commands/sim_tables_command.cpp
  commands/stats_command.cpp
  commands/config_command.cpp
  commands/cut_command.cpp
  commands/decisions_command.cpp
  commands/frames_command.cpp
  commands/index_command.cpp
  commands/info_command.cpp
  commands/live_command.cpp
  commands/option_checks.cpp
  commands/report_command.cpp
  commands/sim_command.cpp
  commands/send_command.cpp
  commands/sim_run_config.cpp)
target_link_libraries(skillscope_commands PUBLIC skillscope::config skillscope::analyzers skillscope::compare
                      skillscope::fit_play skillscope::compare_rollouts skillscope::html_report skillscope::sim
                      skillscope::live skillscope::net skillscope::log CLI11::CLI11
                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(skillscope main.cpp)
target_link_libraries(skillscope PRIVATE skillscope::commands)
skillscope_program(skillscope)
target_compile_definitions(skillscope PRIVATE SKILLSCOPE_VERSION="${PROJECT_VERSION}")
target_compile_definitions(skillscope_commands PRIVATE SKILLSCOPE_VERSION="${PROJECT_VERSION}")
skillscope_warnings(skillscope)

if(SKILLSCOPE_BUILD_GUI)
  add_executable(skillscope-gui gui_main.cpp)
  target_include_directories(skillscope-gui PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(skillscope-gui PRIVATE skillscope::ui skillscope::commands skillscope::config
                      CLI11::CLI11)
  skillscope_program(skillscope-gui)
  target_compile_definitions(skillscope-gui PRIVATE SKILLSCOPE_VERSION="${PROJECT_VERSION}")
  skillscope_warnings(skillscope-gui)
endif()
include(install/install.cmake)
