#include "core/sim/taker_actor.h"

#include <cmath>
#include <algorithm>
#include <vector>

#include "core/sim/ball_dynamics.h"
#include "core/skills/geometry.h"

namespace skillscope::sim {
namespace {
double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// Where to head on the way to `target` (beside the ball) so as to go round, not through,
// the first robot whose body lies on the straight way: a point beside it, `clear` from
// its centre, on the side nearer the way. A robot with the ball in front of it, facing
// the taker, is not in the way: the taker reaches the ball before it.
Eigen::Vector2d way_round(const ActorContext& ctx, const Eigen::Vector2d& ball,
                          const Eigen::Vector2d& target, double clear, double margin) {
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

ClearView clear_view(const Eigen::Vector2d& self, const Eigen::Vector2d& ball,
                     std::span<const Eigen::Vector2d> others, const SimParams& sim, double glance,
                     double shove) {
  ClearView v;
  const Eigen::Vector2d to_ball = ball - self;
  if (to_ball.norm() > 1e-9) v.dir = to_ball.normalized();
  v.strike = ball - v.dir * contact_distance(sim.robot, sim.ball);
  v.reachable = true;
  v.clears = true;
  const double bodies = 2 * sim.robot.radius - shove;       // centre to centre, touching
  const double meets = sim.robot.radius + sim.ball.radius;  // robot centre to ball centre
  const double head_on = std::cos(glance);
  for (const Eigen::Vector2d& o : others) {
    // The drive to the ball comes closer to `o` than touching it, and closer than now (a
    // taker already leaning on a robot may move along or away from it).
    const double path = skills::segment_distance(self, v.strike, o);
    if (path < bodies && path < (self - o).norm() - 1e-6) v.reachable = false;
    // Where the kicked ball first meets o's disc, and the cosine of its incidence there.
    const Eigen::Vector2d rel = ball - o;
    double incidence_cos;
    if (rel.norm() <= meets) {
      incidence_cos = -v.dir.dot(rel.normalized());  // touching o already (on its dribbler)
    } else {
      const double b = rel.dot(v.dir);
      const double disc = b * b - (rel.squaredNorm() - meets * meets);
      if (b >= 0 || disc < 0) continue;  // moving away from o, or passing it by
      const double t = -b - std::sqrt(disc);
      incidence_cos = -v.dir.dot((rel + t * v.dir) / meets);
    }
    if (incidence_cos > head_on) v.clears = false;
  }
  return v;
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

RobotCommand TakerActor::clear_ball(const ActorContext& ctx, const Eigen::Vector2d& ball_now) {
  // Optionally the ball where it will be when T gets there: T's time to cover the way to
  // the contact from rest at its acceleration limit, the ball rolling on at its velocity.
  Eigen::Vector2d ball = ball_now;
  if (p_.clear_lead_ball) {
    const double way =
        std::max(0.0, (ball_now - ctx.self.pos).norm() - contact_distance(sim_.robot, sim_.ball));
    ball += ctx.frame.ball->vel * std::sqrt(2 * way / sim_.robot.a_max);
  }
  // section 4.2: "T would stay on facing direction until rho rotated to a side and then T
  // would kick it away". T faces the ball from where it stands; while the ball is
  // shielded (behind a robot's body, or a kick would drive it into one) it waits close by
  // on its own side; once the ball is exposed within reach it drives through it, the
  // kicker armed, and the ball leaves along T's line at the rules' maximum speed.
  std::vector<Eigen::Vector2d> others;
  for (const auto& r : ctx.frame.robots) {
    if (!(r.team == ctx.self.team && r.id == ctx.self.id)) others.push_back(r.pos);
  }
  const ClearView v = clear_view(ctx.self.pos, ball, others, sim_, p_.clear_glance, p_.clear_shove);
  RobotCommand c;
  c.label = "clear_ball";
  c.target_heading = angle_of(v.dir);
  // Once started, the drive goes through, even if the ball swings in front of the robot
  // meanwhile (the kick then meets the ball where it is); it stops only when the ball goes
  // behind a body again or out of reach.
  if (!v.reachable || (ball - ctx.self.pos).norm() > p_.clear_reach) {
    striking_ = false;
  } else if (v.exposed()) {
    striking_ = true;
  }
  if (striking_) {
    // Through the ball: the centre aims at the ball's centre, so the face meets the ball
    // at speed rather than braking onto it.
    c.target_pos = ball;
    c.kick_speed = p_.clear_kick_speed;
    return c;
  }
  // Wait press_distance from the ball on T's side of it, and off every robot's body: a
  // robot shielding the ball keeps T beside it, on the side T came from.
  const double keep = 2 * sim_.robot.radius + p_.approach.avoid_margin;
  Eigen::Vector2d wait = ball - v.dir * p_.clear_press_distance;
  for (const Eigen::Vector2d& o : others) {
    if ((wait - o).norm() >= keep) continue;
    const Eigen::Vector2d away = ctx.self.pos - o;
    wait = o + (away.norm() > 1e-9 ? Eigen::Vector2d(away.normalized()) : Eigen::Vector2d(-v.dir)) *
                   keep;
  }
  // On the way, pass beside any robot whose body the straight drive would touch.
  c.target_pos =
      detour(ctx.self.pos, wait, others, 2 * sim_.robot.radius, p_.approach.avoid_margin);
  return c;
}

}  // namespace skillscope::sim
