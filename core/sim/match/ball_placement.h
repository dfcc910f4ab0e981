// Ball placement in a simulated match (BALL_PLACEMENT_*): the placing robot takes the ball
// on its dribbler from the side it comes from, carries (or pulls) it to the designated
// position keeping that heading, lets go and backs off;
// every other robot keeps clear of the ball and of its way to the spot.
#pragma once

#include <Eigen/Core>

#include "core/sim/actor.h"
#include "core/world/world_frame.h"

namespace skillscope::sim {

// Filled from the simulated robot (hold_offset) and TeamPlay's placement_* fields.
struct PlacementMotion {
  double hold_offset = 0;       // m, robot centre to the centre of a ball on its dribbler
  double carry_speed = 0;       // m/s while carrying the ball
  double release_distance = 0;  // m from the spot at which the robot lets go
  double back_off = 0;          // m from the ball the robot backs off to
};

// The placing robot's command this step, for the ball at `ball` and the spot `spot`.
RobotCommand place_ball(const world::RobotState& r, const Eigen::Vector2d& ball,
                        const Eigen::Vector2d& spot, const PlacementMotion& m);

// `target` moved, if needed, to at least `clearance` from the segment from `ball` to
// `spot` (the rules keep other robots 0.5 m from it).
Eigen::Vector2d clear_of_placement(const Eigen::Vector2d& target, const Eigen::Vector2d& ball,
                                   const Eigen::Vector2d& spot, double clearance);

}  // namespace skillscope::sim
