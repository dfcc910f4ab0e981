#include "core/sim/taker_actor.h"

#include <cmath>
#include <algorithm>
#include <vector>

#include "core/sim/ball_dynamics.h"

namespace skillscope::sim {
namespace {
double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// Where to head on the way to `target` (beside the ball) so as to go round, not through,
// the first robot whose body lies on the straight way: a point beside it, `clear` from
// its centre, on the side nearer the way. A robot with the ball in front of it, facing
// the taker, is not in the way: the taker reaches the ball before it.
Eigen::Vector2d way_round(const ActorContext& ctx, const Eigen::Vector2d& ball, const Eigen::Vector2d& target,
                          double clear, double margin) {
  const Eigen::Vector2d from = ctx.self.pos;
  const Eigen::Vector2d seg = target - from;
  const double len2 = seg.squaredNorm();
  if (len2 < 1e-12) return target;
  Eigen::Vector2d out = target;
  double first = 2.0;
  for (const auto& r : ctx.frame.robots) {
    if (r.team == ctx.self.team && r.id == ctx.self.id) continue;
    const double t = std::clamp((r.pos - from).dot(seg) / len2, 0.0, 1.0);
    const Eigen::Vector2d closest = from + t * seg;
    if ((r.pos - closest).norm() >= clear || t >= first) continue;
    if ((ball - r.pos).dot(from - r.pos) > 0 && (r.pos - target).norm() < clear) continue;
    first = t;
    Eigen::Vector2d side(-seg.y(), seg.x());
    side.normalize();
    const Eigen::Vector2d off = closest - r.pos;
    if (off.norm() > 1e-6 ? off.dot(side) < 0 : (ball - r.pos).dot(side) < 0) side = -side;
    out = r.pos + side * (clear + margin);
  }
  return out;
}
}  // namespace

const char* taker_mode_name(TakerMode m) {
  return m == TakerMode::kDriveToBall ? "drive_to_ball" : "clear_ball";
}

RobotCommand TakerActor::act(const ActorContext& ctx) {
  if (!ctx.frame.ball) {
    RobotCommand hold;
    hold.target_pos = ctx.self.pos;
    hold.target_heading = ctx.self.heading;
    return hold;
  }
  const Eigen::Vector2d ball = ctx.frame.ball->pos;
  return mode_ == TakerMode::kDriveToBall ? drive_to_ball(ctx, ball) : clear_ball(ctx, ball);
}

RobotCommand TakerActor::drive_to_ball(const ActorContext& ctx, const Eigen::Vector2d& ball) const {
  RobotCommand c;
  c.label = "drive_to_ball";
  const Eigen::Vector2d to_ball = ball - ctx.self.pos;
  const double d = to_ball.norm();
  const Eigen::Vector2d dir = d > 1e-6 ? Eigen::Vector2d(to_ball / d) : Eigen::Vector2d(1, 0);
  // Aim the face into the ball: the taker keeps pushing to take it.
  c.target_pos = ball - dir * (contact_distance(sim_.robot, sim_.ball) - p_.approach.push_depth);
  c.target_heading = angle_of(dir);
  if (p_.drive_around_robots) {
    const double clear = 2 * sim_.robot.radius + p_.approach.avoid_margin;
    c.target_pos = way_round(ctx, ball, c.target_pos, clear, p_.approach.avoid_margin);
  }
  c.dribbler = d < p_.dribbler_range;
  return c;
}

RobotCommand TakerActor::clear_ball(const ActorContext& ctx, const Eigen::Vector2d& ball) {
  // Kick straight toward one of the four field lines: the one whose kicking spot (beside
  // the ball, usually to the right or left of the marked robot) the taker reaches at the
  // least cost, counting the ball's distance to the line at half weight; switch only when
  // another is clearly cheaper, so that the taker does not dither.
  const world::FieldGeometry& f = ctx.frame.field;
  const Eigen::Vector2d dirs[4] = {{0, 1}, {0, -1}, {1, 0}, {-1, 0}};
  const double to_line[4] = {f.width / 2 - ball.y(), f.width / 2 + ball.y(),
                             f.length / 2 - ball.x(), f.length / 2 + ball.x()};
  const double behind = contact_distance(sim_.robot, sim_.ball) + p_.approach.standoff;
  auto cost = [&](int i) {
    return (ctx.self.pos - (ball - dirs[i] * behind)).norm() + 0.5 * std::max(0.0, to_line[i]);
  };
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (cost(i) < cost(best)) best = i;
  }
  if (side_ < 0 || cost(best) + p_.side_hysteresis < cost(side_)) side_ = best;
  const Eigen::Vector2d dir = dirs[side_];

  const Pose pose =
      approach_ball(ctx.self.pos, ctx.self.heading, ctx.self.vel, ball, dir, sim_, p_.approach);
  // Go around the other robots on the way (the ball's approach handles the ball).
  std::vector<Eigen::Vector2d> others;
  for (const auto& r : ctx.frame.robots) {
    if (!(r.team == ctx.self.team && r.id == ctx.self.id)) others.push_back(r.pos);
  }
  RobotCommand c;
  c.label = "clear_ball";
  c.target_pos =
      detour(ctx.self.pos, pose.pos, others, 2 * sim_.robot.radius + p_.approach.avoid_margin);
  c.target_heading = pose.heading;
  if (pose.kick_ready) c.kick_speed = p_.clear_kick_speed;
  return c;
}

}  // namespace skillscope::sim
