// The fused state of the world at one instant: what every analysis consumes. SI units.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/robot_id.h"
#include "core/common/time.h"
#include "core/world/field_geometry.h"
#include "core/world/referee_state.h"

namespace skillscope::world {

// core/common/robot_id.h: the team colours and the robot identity, shared by the engine.
using skillscope::opponent;
using skillscope::RobotId;
using skillscope::team_name;
using skillscope::TeamColor;

struct RobotState {
  TeamColor team = TeamColor::kYellow;
  std::uint32_t id = 0;
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();  // m
  double heading = 0;                             // rad, in (-pi, pi]; see heading_known
  // False when the log never gave this robot's orientation (an optional field of the
  // detection and tracker messages): `heading` and `omega` are then 0 and mean nothing.
  bool heading_known = true;
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();  // m/s
  double omega = 0;                               // rad/s
  bool seen = true;                               // detected in this frame's camera cycle
  Duration age;                                   // time since it was last detected
  RobotId robot_id() const { return {team, id}; }
};

struct BallState {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();  // m, on the ground plane
  double z = 0;                                   // m, height when known (chips), else 0
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();  // m/s
  bool seen = true;
  Duration age;
};

struct WorldFrame {
  std::uint64_t index = 0;  // 0, 1, 2, ... in the order frames are produced
  // The log segment the frame belongs to (log::RecordView::segment): a new segment starts
  // with fresh filters, and analyzers reset their time-based state where it changes.
  std::uint32_t segment = 0;
  Timestamp time;                  // receiver clock: the latest packet of the frame's camera cycle
  double t_capture = 0;            // vision capture time of the fused estimate, s
  std::optional<BallState> ball;   // nullopt while no ball track exists
  std::vector<RobotState> robots;  // both teams, sorted by (team, id)
  RefereeState referee;
  FieldGeometry field;

  // Robots of one team, in id order.
  std::vector<const RobotState*> team(TeamColor c) const;
  std::optional<const RobotState*> robot(TeamColor c, std::uint32_t id) const;
};

}  // namespace skillscope::world
