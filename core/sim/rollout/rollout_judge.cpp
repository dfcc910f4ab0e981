#include "core/sim/rollout/rollout_judge.h"

#include <cmath>
#include <limits>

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
    if (e.time - kick_time_ >= p_.judge.own_contact_time) kicker_.reset();
    return std::nullopt;
  }
  const auto receiver = world.robot(e.robot);
  if (receiver && receives(*receiver, world.ball().pos, p_.judge)) {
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
  if (ball_out_of_field(ball.pos, world.field(), p_.sim.ball.radius))
    return world::RolloutEnd::kOut;
  // The nearest robot of each team to the ball.
  const world::WorldFrame f = world.frame();
  double ours = std::numeric_limits<double>::infinity(), theirs = ours;
  for (const auto& r : f.robots) {
    const double d = (r.pos - ball.pos).norm();
    (r.team == team_ ? ours : theirs) = std::min(r.team == team_ ? ours : theirs, d);
  }
  const double now = world.time();
  if (steal_.update(now, theirs)) return world::RolloutEnd::kLost;
  if (now >= p_.horizon - 1e-9) {
    const bool kept = !kicker_ && ours < theirs && ours <= p_.holder_distance;
    return kept ? world::RolloutEnd::kKept : world::RolloutEnd::kTimeout;
  }
  return std::nullopt;
}

}  // namespace skillscope::sim
