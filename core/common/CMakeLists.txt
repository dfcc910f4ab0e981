# Shared basics: results and errors, time, angles, the seed mixer, robot identity, range checks.
skillscope_library(common angles.cpp declared_ranges.cpp range_check.cpp result.cpp splitmix.cpp)
target_link_libraries(skillscope_common PRIVATE skillscope::proto)
