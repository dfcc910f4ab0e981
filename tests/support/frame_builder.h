// Hand-built WorldFrames (FrameBuilder) for the skills and analyzers tests.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::testing {

using world::TeamColor;

// A frame on the default 9 x 6 m field with the ball at `ball`; yellow attacks +x.
class FrameBuilder {
 public:
  explicit FrameBuilder(Eigen::Vector2d ball = {0, 0}, std::uint64_t index = 1) {
    frame_.index = index;
    frame_.time = Timestamp::from_seconds(100.0 + static_cast<double>(index) / 60.0);
    world::BallState b;
    b.pos = ball;
    frame_.ball = b;
    frame_.referee.known = true;
    frame_.referee.blue_on_positive_half = true;
  }
  FrameBuilder& robot(TeamColor team, std::uint32_t id, Eigen::Vector2d pos, double heading = 0,
                      Eigen::Vector2d vel = {0, 0}) {
    world::RobotState r;
    r.team = team;
    r.id = id;
    r.pos = pos;
    r.heading = heading;
    r.vel = vel;
    frame_.robots.push_back(r);
    std::sort(frame_.robots.begin(), frame_.robots.end(), [](const auto& a, const auto& b) {
      return a.team != b.team ? a.team < b.team : a.id < b.id;
    });
    return *this;
  }
  FrameBuilder& yellow(std::uint32_t id, Eigen::Vector2d pos, double heading = 0) {
    return robot(TeamColor::kYellow, id, pos, heading);
  }
  FrameBuilder& blue(std::uint32_t id, Eigen::Vector2d pos, double heading = 0) {
    return robot(TeamColor::kBlue, id, pos, heading);
  }
  FrameBuilder& no_ball() {
    frame_.ball.reset();
    return *this;
  }
  world::WorldFrame build() const { return frame_; }

 private:
  world::WorldFrame frame_;
};

inline const world::RobotState& robot_of(const world::WorldFrame& f, TeamColor team,
                                         std::uint32_t id) {
  for (const auto& r : f.robots) {
    if (r.team == team && r.id == id) return r;
  }
  return f.robots.front();
}

// Yellow 0 at the origin side of a ball at (0.095, 0), facing +x: the ball on its dribbler.
inline Eigen::Vector2d carrier_pos(const Eigen::Vector2d& ball, double heading,
                                   const skills::SkillsConfig& cfg) {
  return ball - Eigen::Vector2d(std::cos(heading), std::sin(heading)) * cfg.dribble_radius();
}

}  // namespace skillscope::testing
