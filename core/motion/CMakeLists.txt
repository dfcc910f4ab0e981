# Time-optimal 1D/2D trajectories and the ball's rolling model.
skillscope_library(motion ball_model.cpp trajectory.cpp)
target_link_libraries(skillscope_motion PUBLIC skillscope::common Eigen3::Eigen)
