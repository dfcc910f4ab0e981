#include "core/sim/kick_policy.h"

#include <cmath>
#include <vector>

namespace skillscope::sim {

KickPolicy::KickPolicy(const SimParams& sim, const KickPolicyParams& p)
    : sim_(sim), p_(p), ball_model_{sim.ball.acc_slide, sim.ball.acc_roll, sim.ball.k_switch} {}

RobotCommand KickPolicy::act(const ActorContext& ctx) {
  RobotCommand c;
  c.label = "kick";
  c.target_pos = ctx.self.pos;
  c.target_heading = ctx.self.heading;
  if (!ctx.frame.ball) return c;
  const Eigen::Vector2d ball = ctx.frame.ball->pos;
  const Eigen::Vector2d to_target = ctx.pass_target - ball;
  const double d = to_target.norm();
  if (d < 1e-6) return c;
  const Pose pose = approach_ball(ctx.self.pos, ctx.self.heading, ctx.self.vel, ball, to_target / d,
                                  sim_, p_.approach);
  std::vector<Eigen::Vector2d> others;
  for (const auto& r : ctx.frame.robots) {
    if (!(r.team == ctx.self.team && r.id == ctx.self.id)) others.push_back(r.pos);
  }
  c.target_pos =
      detour(ctx.self.pos, pose.pos, others, 2 * sim_.robot.radius + p_.approach.avoid_margin);
  c.target_heading = pose.heading;
  if (pose.kick_ready) {
    c.kick_speed = ball_model_.kick_speed_for(d, p_.arrival_speed, sim_.kicker.max_speed);
  }
  return c;
}

}  // namespace skillscope::sim
