# Skill variants compared on the same frames (docs/compare.md): decisions diff, divergent
# spans, the observational estimate. Qt-free; the command and a GUI call it alike.
skillscope_library(compare compare_report.cpp comparison_reader.cpp comparison_store.cpp compare_run.cpp
  divergence.cpp frame_fanout.cpp observational.cpp rollout_report.cpp rollout_store.cpp shared_targets.cpp
  target_groups.cpp wilson.cpp)
target_link_libraries(skillscope_compare PUBLIC skillscope::analyzers skillscope::skills skillscope::world
                                         skillscope::common Threads::Threads)
target_link_libraries(skillscope_compare PRIVATE nlohmann_json::nlohmann_json)
# The part of compare that plays the divergent spans' rollouts in the simulator
# (rollouts/): its own library, so that compare itself, like the analyzers, does not link
# the simulator.
add_subdirectory(rollouts)
