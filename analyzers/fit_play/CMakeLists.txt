# The team play of each side fitted to logged play (`skillscope fit-play`, docs/analyzers.md):
# from the analyzers' episodes and the frames they ran over to the simulator's
# TeamPlayConfig, with uncertainties. Qt-free and, like the analyzers, not linked to the
# simulator: the config part it writes is protobuf text the simulator reads.
skillscope_library(fit_play fit_format.cpp fit_logs.cpp play_fit.cpp play_record.cpp play_samples.cpp)
target_link_libraries(skillscope_fit_play PUBLIC skillscope::analyzers skillscope::world skillscope::common
                                          PRIVATE skillscope::proto nlohmann_json::nlohmann_json)
