// The simulated world: Box2D rigid bodies for robots, ball and boundary walls, plus the
// ball forces of ball_dynamics.h and per-robot motion control. Deterministic: the same
// calls in the same order give bit-identical states.
#pragma once

#include <Eigen/Core>
#include <compare>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/time.h"
#include "core/sim/actor.h"
#include "core/sim/sim_config.h"
#include "core/world/world_frame.h"

namespace skillscope::sim {

using skillscope::RobotId;  // core/common/robot_id.h

enum class BallEventKind { kTouch, kKick, kDribbleStart, kDribbleEnd };
const char* ball_event_name(BallEventKind k);

struct BallEvent {
  double time = 0;  // s of simulated time
  BallEventKind kind = BallEventKind::kTouch;
  RobotId robot;
  double speed = 0;  // ball speed right after the event, m/s
};

class SimWorld {
 public:
  // The walls stand at the outer edge of the field's boundary area.
  explicit SimWorld(const SimParams& params = {}, const world::FieldGeometry& field = {});
  ~SimWorld();
  SimWorld(SimWorld&&) noexcept;
  SimWorld& operator=(SimWorld&&) noexcept;

  void add_robot(RobotId robot, const Eigen::Vector2d& pos, double heading);
  void place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel = Eigen::Vector2d::Zero());
  // A robot's velocity (m/s) and angular velocity (rad/s), e.g. a start from a logged frame.
  void set_robot_velocity(RobotId robot, const Eigen::Vector2d& vel, double omega);
  // A robot's own speed (m/s) and acceleration (m/s^2) limits in place of params().robot's
  // v_max and a_max (e.g. a team's fitted play); unset leaves the robot config's.
  void set_robot_limits(RobotId robot, std::optional<double> v_max, std::optional<double> a_max);
  // The command stays in force until replaced. Unknown robots are ignored.
  void set_command(RobotId robot, const RobotCommand& cmd);
  void set_referee(const world::RefereeState& referee);
  // Receiver time of simulated t = 0 in frames (default: 0).
  void set_start_time(Timestamp t0);

  void step();             // one physics step of params().physics_dt
  void step(Duration dt);  // as many whole physics steps as fit in dt (at least one)

  double time() const;  // s since construction
  std::uint64_t steps() const;
  const SimParams& params() const;
  const world::FieldGeometry& field() const;

  // The true state; robots sorted by (team, id).
  world::WorldFrame frame() const;
  world::BallState ball() const;
  std::optional<world::RobotState> robot(RobotId robot) const;
  // Robots whose running dribbler had the ball in its zone during the last step.
  std::vector<RobotId> ball_on_dribbler() const;
  // Events since the last call, in time order.
  std::vector<BallEvent> take_events();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skillscope::sim
