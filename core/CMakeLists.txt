# The engine: no Qt below this folder. One library per subfolder, in dependency order:
# common <- log <- world <- skills <- sim, with motion beside them (docs/architecture.md).
add_subdirectory(common)
add_subdirectory(log)
add_subdirectory(motion)
add_subdirectory(world)
add_subdirectory(skills)
add_subdirectory(sim)
add_subdirectory(net)

# skillscope::core links every engine library, for code that wants the whole engine.
add_library(skillscope_core INTERFACE)
add_library(skillscope::core ALIAS skillscope_core)
target_link_libraries(skillscope_core INTERFACE skillscope::common skillscope::log
                      skillscope::motion skillscope::world skillscope::skills skillscope::sim)
