// A scripted world for analyzer tests: robots move as told, the ball sits on a dribbler
// or rolls with constant deceleration, and robots that are told to can catch it.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "core/world/world_frame.h"

namespace skillscope::testing {

class ScriptedScene {
 public:
  explicit ScriptedScene(double rate_hz = 60);

  world::RobotState& add(world::TeamColor team, std::uint32_t id, Eigen::Vector2d pos,
                         double heading);
  world::RobotState& robot(world::TeamColor team, std::uint32_t id);
  world::BallState& ball() { return *frame_.ball; }
  world::WorldFrame& frame() { return frame_; }

  // Puts the ball on the robot's dribbler; it follows the robot until kicked.
  void attach(world::TeamColor team, std::uint32_t id);
  // Kicks the held ball along the holder's heading.
  void kick(double speed);
  // Robots allowed to catch a free ball that reaches their dribbler.
  void set_catcher(world::TeamColor team, std::uint32_t id, bool catches);

  // Advances by `seconds`, calling `each` before every step, appending frames to `out`.
  void run(double seconds, std::vector<world::WorldFrame>& out,
           const std::function<void(ScriptedScene&, double t)>& each = {});

  double rolling_deceleration = 0.5;  // m/s^2
  double dribbler_offset = 0.09;      // m from the robot centre to the held ball centre

 private:
  void step();
  void place_held_ball();

  double dt_;
  world::WorldFrame frame_;
  std::optional<std::pair<world::TeamColor, std::uint32_t>> holder_;
  std::optional<std::pair<world::TeamColor, std::uint32_t>> last_kicker_;
  double since_kick_ = 1e9;
  std::vector<std::pair<world::TeamColor, std::uint32_t>> catchers_;
};

}  // namespace skillscope::testing
