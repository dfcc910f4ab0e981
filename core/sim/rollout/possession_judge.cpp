#include "core/sim/rollout/possession_judge.h"

#include <cmath>
#include <limits>

#include "core/sim/judging.h"

namespace skillscope::sim {

std::optional<world::RolloutEnd> PossessionJudge::on_event(const BallEvent& e) {
  using world::RolloutEnd;
  const bool ours = e.robot.team == team_;
  if (e.kind == BallEventKind::kKick) {
    // Kicked again before anyone got it: the truth's "other", a possession the team kept.
    if (kicker_) return RolloutEnd::kKept;
    if (!ours) return RolloutEnd::kTimeout;  // the opponents had the ball: no possession counted
    kicker_ = e.robot;
    kick_time_ = e.time;
    ++kicks_;
    dribbling_.reset();
    return std::nullopt;
  }
  if (kicker_) {
    const bool kicker = e.robot == *kicker_;
    if (!kicker || e.time - kick_time_ > p_.truth.kicker_grace) {
      if (kicker) return RolloutEnd::kKept;  // the kicker's own ball again ("other")
      return ours ? RolloutEnd::kCompleted : RolloutEnd::kLost;  // completed or intercepted
    }
    return std::nullopt;
  }
  if (e.kind == BallEventKind::kDribbleStart) {
    if (!ours) {
      const bool steal =
          dribbling_ && dribbling_->team == team_ && e.time - dribble_end_ < p_.truth.steal_window;
      return steal ? RolloutEnd::kLost : RolloutEnd::kTimeout;  // a steal, or a loose ball
    }
    dribbling_ = e.robot;
    dribble_end_ = std::numeric_limits<double>::infinity();
  } else if (e.kind == BallEventKind::kDribbleEnd && dribbling_ && e.robot == *dribbling_) {
    dribble_end_ = e.time;
  }
  return std::nullopt;
}

std::optional<world::RolloutEnd> PossessionJudge::update(const SimWorld& world,
                                                         const std::vector<BallEvent>& events) {
  for (const BallEvent& e : events) {
    if (auto end = on_event(e)) return end;
  }
  const world::BallState ball = world.ball();
  const world::FieldGeometry& field = world.field();
  if (ball_out_of_field(ball.pos, field, p_.ball_radius)) {
    if (!kicker_) return world::RolloutEnd::kTimeout;  // out without a kick: none counted
    const bool goal =
        std::abs(ball.pos.y()) < field.goal_width / 2 && ball.pos.x() * side_ > field.length / 2;
    scored_ = goal;
    return goal ? world::RolloutEnd::kKept : world::RolloutEnd::kOut;
  }
  if (world.time() < p_.horizon - 1e-9) return std::nullopt;
  // The horizon: kept when the team holds the ball (its robot the nearest, this near) and
  // no kick is on its way.
  const world::WorldFrame f = world.frame();
  double ours = std::numeric_limits<double>::infinity(), theirs = ours;
  for (const auto& r : f.robots) {
    double& d = r.team == team_ ? ours : theirs;
    d = std::min(d, (r.pos - ball.pos).norm());
  }
  const bool kept = !kicker_ && ours < theirs && ours <= p_.holder_distance;
  return kept ? world::RolloutEnd::kKept : world::RolloutEnd::kTimeout;
}

}  // namespace skillscope::sim
