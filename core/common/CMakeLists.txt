# Shared basics: results and errors, time, angles, the seed mixer, robot identity, range checks.
skillscope_library(common angles.cpp range_check.cpp result.cpp splitmix.cpp)
