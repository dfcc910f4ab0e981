# Shared basics: results and errors, time, angles, the seed mixer, robot identity.
skillscope_library(common angles.cpp result.cpp splitmix.cpp)
