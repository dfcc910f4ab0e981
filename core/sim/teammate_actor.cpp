#include "core/sim/teammate_actor.h"

#include <cmath>
#include <vector>

#include "core/sim/ball_approach.h"

namespace skillscope::sim {
namespace {
double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }
}  // namespace

Eigen::Vector2d TeammateActor::open_point(const ActorContext& ctx, const Eigen::Vector2d& ball,
                                          double* clearance) const {
  std::vector<Eigen::Vector2d> opponents;
  for (const auto& r : ctx.frame.robots) {
    if (r.team != ctx.self.team) opponents.push_back(r.pos);
  }
  const double half_width = sim_.robot.radius + sim_.ball.radius;
  auto score = [&](const Eigen::Vector2d& q) {
    return lane_clearance(ball, q, opponents, half_width) -
           p_.distance_penalty * (q - ctx.self.pos).norm();
  };
  Eigen::Vector2d best = has_target_ ? target_ : ctx.self.pos;
  double best_score = score(best) + p_.keep_margin;
  const Eigen::Vector2d span = p_.area_max - p_.area_min;
  const int nx = static_cast<int>(std::floor(span.x() / p_.grid_step + 1e-9));
  const int ny = static_cast<int>(std::floor(span.y() / p_.grid_step + 1e-9));
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const Eigen::Vector2d q = p_.area_min + Eigen::Vector2d(i * p_.grid_step, j * p_.grid_step);
      const double s = score(q);
      if (s > best_score) {
        best_score = s;
        best = q;
      }
    }
  }
  if (clearance) *clearance = lane_clearance(ball, best, opponents, half_width);
  return best;
}

bool TeammateActor::pass_incoming(const ActorContext& ctx) const {
  const auto& b = *ctx.frame.ball;
  const double speed = b.vel.norm();
  if (speed < p_.receive_speed) return false;
  const Eigen::Vector2d dir = b.vel / speed;
  const Eigen::Vector2d rel = ctx.self.pos - b.pos;
  const double along = rel.dot(dir);
  if (along <= 0) return false;
  return std::abs(dir.x() * rel.y() - dir.y() * rel.x()) < p_.receive_radius;
}

RobotCommand TeammateActor::act(const ActorContext& ctx) {
  RobotCommand c;
  c.target_pos = ctx.self.pos;
  c.target_heading = ctx.self.heading;
  if (!ctx.frame.ball) return c;
  const auto& b = *ctx.frame.ball;
  if (pass_incoming(ctx)) {
    // Step sideways onto the ball's line, facing the ball. The area bounds where rho2 gets
    // open (section 4.2), not where it may take a pass: a pass crossing just beyond its
    // edge is still received (inside the field lines, a robot radius in).
    const Eigen::Vector2d dir = b.vel.normalized();
    const double along = (ctx.self.pos - b.pos).dot(dir);
    const Eigen::Vector2d half(ctx.frame.field.length / 2 - sim_.robot.radius,
                               ctx.frame.field.width / 2 - sim_.robot.radius);
    c.target_pos = (b.pos + dir * along).cwiseMax(-half).cwiseMin(half);
    c.target_heading = angle_of(-dir);
    c.dribbler = true;
    c.label = "receive";
    return c;
  }
  if (!has_target_ || ctx.time - last_choice_ >= p_.reevaluate) {
    target_ = open_point(ctx, b.pos);
    has_target_ = true;
    last_choice_ = ctx.time;
  }
  c.target_pos = target_;
  c.target_heading = angle_of(b.pos - ctx.self.pos);
  c.dribbler = (b.pos - ctx.self.pos).norm() < p_.catch_range;  // a loose ball nearby
  c.label = "get_open";
  return c;
}

}  // namespace skillscope::sim
