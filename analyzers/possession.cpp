#include "analyzers/possession.h"

#include <utility>

namespace skillscope::analyzers {

std::optional<RobotId> PossessionTracker::holder() const {
  if (!team_) return std::nullopt;
  return side(*team_).closest.robot;
}

void PossessionTracker::set_team(std::optional<world::TeamColor> t, Timestamp now) {
  if (t == team_) return;
  PossessionChange c;
  c.time = now;
  c.from = team_;
  c.to = t;
  team_ = t;
  c.robot = holder();
  changes_.push_back(c);
}

void PossessionTracker::update_steal(world::TeamColor c, Timestamp now) {
  Side& s = side(c);
  const double steal_radius = cfg_.robot_radius + cfg_.ball_radius + cfg_.steal_tolerance;
  if (s.closest.distance > steal_radius) {
    s.steal_since.reset();
    s.steal_victim.reset();
    s.steal_reported = false;
    return;
  }
  if (!s.steal_since) {
    s.steal_since = now;
    // Only a stretch that began while the other team held the ball at its robot can be
    // a steal; catching the other team's pass in flight is an interception.
    if (team_ && *team_ != c && side(*team_).near) s.steal_victim = team_;
  }
  if (!s.steal_reported && s.steal_victim &&
      now - *s.steal_since >= Duration::seconds(cfg_.steal_time)) {
    steals_.push_back({*s.steal_since, *s.closest.robot, *s.steal_victim});
    s.steal_reported = true;
  }
}

void PossessionTracker::update(const world::WorldFrame& f, bool pass_in_flight) {
  const Timestamp now = f.time;
  for (auto c : {world::TeamColor::kYellow, world::TeamColor::kBlue}) side(c).closest = {};
  if (!f.ball) return;
  const Eigen::Vector2d ball = f.ball->pos;
  for (const auto& r : f.robots) {
    Closest& cl = side(r.team).closest;
    const double d = (r.pos - ball).norm();
    if (d < cl.distance) cl = {RobotId{r.team, r.id}, d};
  }
  const double base = cfg_.robot_radius + cfg_.ball_radius;
  for (auto c : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    Side& s = side(c);
    const bool was = s.near;
    s.near = s.closest.distance <= base + (was ? cfg_.far_margin : cfg_.near_margin);
    if (s.near && !was) s.near_since = now;
    if (!s.near) s.near_since.reset();
    const bool far = s.closest.distance > base + cfg_.far_margin;
    if (far && !s.far_since) s.far_since = now;
    if (!far) s.far_since.reset();
  }
  // Steals are judged before possession moves, against the team that held the ball.
  for (auto c : {world::TeamColor::kYellow, world::TeamColor::kBlue}) update_steal(c, now);

  if (f.ball->z > cfg_.max_ball_height) return;  // a flying ball changes nothing
  const Side& y = side(world::TeamColor::kYellow);
  const Side& b = side(world::TeamColor::kBlue);
  contested_ = y.near && b.near;
  const Duration hold = Duration::seconds(cfg_.hold_time);
  if (y.near && !b.near && now - *y.near_since >= hold) {
    set_team(world::TeamColor::kYellow, now);
  } else if (b.near && !y.near && now - *b.near_since >= hold) {
    set_team(world::TeamColor::kBlue, now);
  } else if (!pass_in_flight && y.far_since && b.far_since) {
    const Timestamp both_far = std::max(*y.far_since, *b.far_since);
    if (now - both_far >= Duration::seconds(cfg_.release_time)) set_team(std::nullopt, now);
  }
}

}  // namespace skillscope::analyzers
