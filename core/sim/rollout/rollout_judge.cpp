#include "core/sim/rollout/rollout_judge.h"

#include <cmath>
#include <limits>

#include "core/common/angles.h"

namespace skillscope::sim {

std::optional<world::RolloutEnd> RolloutJudge::on_event(const SimWorld& world, const BallEvent& e) {
  const bool ours = e.robot.team == team_;
  if (e.kind == BallEventKind::kKick) {
    if (!ours) return world::RolloutEnd::kLost;  // cleared away
    kicker_ = e.robot;
    kick_time_ = e.time;
    ++kicks_;
    return std::nullopt;
  }
  if (e.kind != BallEventKind::kTouch || !kicker_) return std::nullopt;
  if (!ours) {
    // Touched by an opponent: the pass is over; lost once the opponent holds the ball
    // for steal_time (an interception), loose if it only deflected it.
    kicker_.reset();
    return std::nullopt;
  }
  if (e.robot == *kicker_) {
    if (e.time - kick_time_ >= p_.own_contact_time) kicker_.reset();
    return std::nullopt;
  }
  const auto receiver = world.robot(e.robot);
  const Eigen::Vector2d rel = world.ball().pos - receiver->pos;
  const double bearing = std::atan2(rel.y(), rel.x()) - receiver->heading;
  if (std::abs(std::remainder(bearing, 2 * kPi)) <= p_.receive_bearing) {
    return world::RolloutEnd::kCompleted;
  }
  kicker_.reset();  // deflected off a teammate's body: loose
  return std::nullopt;
}

std::optional<world::RolloutEnd> RolloutJudge::update(const SimWorld& world,
                                                      const std::vector<BallEvent>& events) {
  for (const BallEvent& e : events) {
    if (auto end = on_event(world, e)) return end;
  }
  if (kicker_) {
    for (const RobotId& r : world.ball_on_dribbler()) {
      if (r.team == team_ && !(r == *kicker_)) return world::RolloutEnd::kCompleted;
    }
  }
  const world::BallState ball = world.ball();
  const world::FieldGeometry& field = world.field();
  if (std::abs(ball.pos.x()) > field.length / 2 + p_.sim.ball.radius ||
      std::abs(ball.pos.y()) > field.width / 2 + p_.sim.ball.radius) {
    return world::RolloutEnd::kOut;
  }
  // The nearest robot of each team to the ball.
  const world::WorldFrame f = world.frame();
  double ours = std::numeric_limits<double>::infinity(), theirs = ours;
  for (const auto& r : f.robots) {
    const double d = (r.pos - ball.pos).norm();
    (r.team == team_ ? ours : theirs) = std::min(r.team == team_ ? ours : theirs, d);
  }
  const double reach = p_.sim.robot.radius + p_.sim.ball.radius + p_.steal_tolerance;
  const double now = world.time();
  if (theirs <= reach) {
    if (!steal_start_) steal_start_ = now;
    if (now - *steal_start_ >= p_.steal_time - 1e-9) return world::RolloutEnd::kLost;
  } else {
    steal_start_.reset();
  }
  if (now >= p_.horizon - 1e-9) {
    const bool kept = !kicker_ && ours < theirs && ours <= p_.holder_distance;
    return kept ? world::RolloutEnd::kKept : world::RolloutEnd::kTimeout;
  }
  return std::nullopt;
}

}  // namespace skillscope::sim
