// Geometry shared by the simulated behaviours: lanes, and getting behind the ball to push
// or kick it in a chosen direction without driving through it.
#pragma once

#include <Eigen/Core>
#include <span>

#include "core/sim/sim_config.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

// Angular clearance (rad) of the straight lane from `from` to `to`: the smallest angle
// between the lane and an obstacle disc of radius `half_width`, over the obstacles nearer
// than `to`; negative when an obstacle blocks the lane; pi when none is in the way.
double lane_clearance(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                      std::span<const Eigen::Vector2d> obstacles, double half_width);

// Target to head for on the way from `from` to `to`: `to` itself when the segment keeps
// `clearance` (centre to centre) from every obstacle, else a point `margin` beyond that
// clearance beside the first obstacle in the way, on the side nearer the segment.
Eigen::Vector2d detour(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                       std::span<const Eigen::Vector2d> obstacles, double clearance,
                       double margin = 0.02);

struct ApproachParams {
  // Defaults: config::ApproachConfig (proto/skillscope_sim.proto), their single source.
  static const config::ApproachConfig& proto_defaults() {
    return config::ApproachConfig::default_instance();
  }
  // m, gap between the face and the ball while lining up
  double standoff = proto_defaults().standoff();
  // m, centre distance from the ball while going around it
  double circle_radius = proto_defaults().circle_radius();
  // rad (15 deg): close enough to the line to drive in
  double aligned = proto_defaults().aligned_rad();
  // rad, how far around the ball one waypoint may reach
  double max_step = proto_defaults().max_step_rad();
  // m: driving in, the face aims this far into the ball
  double push_depth = proto_defaults().push_depth();
  // m added to two robot radii when going around a robot
  double avoid_margin = proto_defaults().avoid_margin();
  // rad (3 deg): heading error below which a kick may fire
  double kick_heading = proto_defaults().kick_heading_rad();
  // m: and the robot centre this close to the kick line
  double kick_lateral = proto_defaults().kick_lateral();
  // m/s: and moving sideways slower than this (the ball keeps it)
  double kick_drift = proto_defaults().kick_drift();
};

struct Pose {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  double heading = 0;
  bool aligned = false;     // on the line behind the ball, facing `dir`: push or kick now
  bool kick_ready = false;  // aligned, facing `dir` and on its line: kick now
};

// Where a robot at `robot` should go to push or kick the ball at `ball` along the unit
// vector `dir`: around the ball on a circle when it is on the wrong side, then to the
// standoff point behind it, then into the ball.
Pose approach_ball(const Eigen::Vector2d& robot, double heading, const Eigen::Vector2d& robot_vel,
                   const Eigen::Vector2d& ball, const Eigen::Vector2d& dir, const SimParams& sim,
                   const ApproachParams& p);

}  // namespace skillscope::sim
