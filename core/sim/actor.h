// What drives a simulated robot: an Actor turns the world, as the robot's team sees it,
// into a command every control step. Opponents, teammates and the passer's policies
// (the baseline here, the skills engine's approaches later) all implement it.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>

#include "core/sim/random.h"
#include "core/world/world_frame.h"

namespace skillscope::sim {

// One control step's command to a robot; the motion controller reaches the pose with the
// robot's limits, re-planning every physics step.
struct RobotCommand {
  Eigen::Vector2d target_pos = Eigen::Vector2d::Zero();  // m, world frame
  double target_heading = 0;                             // rad
  bool dribbler = false;
  // Kick at this speed (m/s) as soon as the ball is on the kicker face; stays armed for
  // as long as the actor keeps sending it.
  std::optional<double> kick_speed;
  // A prescribed motion instead of a pose (e.g. D_R's s = omega R and omega, D_M's turn in
  // place): when set, the robot tracks this velocity / angular velocity within its
  // acceleration limits instead of planning to target_pos / target_heading.
  std::optional<Eigen::Vector2d> velocity;  // m/s, world frame
  std::optional<double> angular_velocity;   // rad/s, counter-clockwise positive
  // Tighter limits for this command (e.g. while dribbling); nullopt keeps the robot's.
  std::optional<double> max_speed;  // m/s
  std::optional<double> max_omega;  // rad/s
  // What the actor is doing ("kick", "drive_to_ball", a skill's name): ground truth only.
  std::string label;
};

// Everything an actor may look at besides the frame.
struct ActorContext {
  const world::WorldFrame& frame;  // true state, SI units
  const world::RobotState& self;
  Eigen::Vector2d pass_target;  // pt: where the team wants the ball (the teammate)
  double time = 0;              // s since the episode started
  Random& rng;                  // the actor's own deterministic stream
};

class Actor {
 public:
  virtual ~Actor() = default;
  virtual RobotCommand act(const ActorContext& ctx) = 0;
  virtual std::string_view name() const = 0;
};

}  // namespace skillscope::sim
