# The one project-config loader (skills, analyzers, simulator and fusion parts, validated
# alike, with the file's hash) that every command and the GUI call. It sits above the
# analyzers and the simulator, whose typed parts it fills, and below the commands, the
# replay engine and the GUI (docs/architecture.md). Added from the top level after them.
skillscope_library(config project_config.cpp checked_config.cpp PRIVATE_HEADERS checked_config.h)
target_link_libraries(skillscope_config PUBLIC skillscope::analyzers skillscope::sim skillscope::skills
                                        skillscope::world skillscope::common skillscope::proto)
