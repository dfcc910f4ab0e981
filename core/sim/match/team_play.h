// A simulated team's defending roles while the opponents hold the ball: the robot nearest
// the ball presses the holder in a share of the opponents' spells of possession (closes it
// down, and in some of them then tackles) and blocks the way to its own goal in the others;
// supporters mark the opponents' field players.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "core/world/world_frame.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct TeamPlay {
  // Defaults: config::TeamPlayConfig (proto/skillscope_sim.proto), their single source.
  static const config::TeamPlayConfig& proto_defaults() {
    return config::TeamPlayConfig::default_instance();
  }
  double press_rate = proto_defaults().press_rate();          // share of spells pressed
  double block_distance = proto_defaults().block_distance();  // m from the ball
  bool marking = proto_defaults().marking();
  double mark_distance = proto_defaults().mark_distance();      // m from the marked robot
  double holder_distance = proto_defaults().holder_distance();  // m: an opponent holds
  double press_distance = proto_defaults().press_distance();    // m beyond the ball
  double tackle_rate = proto_defaults().tackle_rate();          // share of pressed spells tackled
  double tackle_delay = proto_defaults().tackle_delay();        // s of closing down before a tackle
  // m kept from the ball at the opponents' free kick, until it has moved free_kick_moved
  double free_kick_distance = proto_defaults().free_kick_distance();
  double free_kick_moved = proto_defaults().free_kick_moved();  // m
  // Ball placement: m/s carrying the ball, m from the spot it lets go, m it backs off.
  double placement_speed = proto_defaults().placement_speed();
  double placement_release = proto_defaults().placement_release();
  double placement_back_off = proto_defaults().placement_back_off();
  // The team's robots' motion limits, m/s and m/s^2; unset: the robot config's.
  std::optional<double> max_speed, max_accel;
};

// The opponent of `team` holding the ball: its centre within holder_distance of the ball
// and nearer the ball than every robot of `team`.
std::optional<const world::RobotState*> opponent_holder(const world::WorldFrame& f,
                                                        world::TeamColor team,
                                                        const TeamPlay& play);

// Where a robot blocks the way from the ball to the goal at `own_goal`.
Eigen::Vector2d block_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& own_goal,
                           const TeamPlay& play);

// Where a presser closes down the holder at `holder`: press_distance beyond the ball on
// the holder's line through it, in the way of its kick.
Eigen::Vector2d press_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& holder,
                           const TeamPlay& play);

// Marking: each of `markers` (robot ids of `team`, in order) takes the nearest opponent
// field player not yet taken, leaving out the ball holder and the opponents' keeper
// (`opponent_keeper`, robot 0 in a simulated match); returns (marker id, spot between that
// opponent and the ball).
std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> marking_spots(
    const world::WorldFrame& f, world::TeamColor team, const std::vector<std::uint32_t>& markers,
    std::optional<std::uint32_t> holder, const TeamPlay& play, std::uint32_t opponent_keeper = 0);

}  // namespace skillscope::sim
