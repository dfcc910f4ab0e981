#include "core/sim/skill_actor.h"

#include <cmath>

#include "core/skills/alignment.h"
#include "core/skills/rng.h"
#include "core/skills/sda.h"
#include "core/skills/skills.h"
#include "core/skills/target.h"

namespace skillscope::sim {

SkillActor::SkillActor(std::optional<skills::Skill> fixed, const skills::SkillsConfig& cfg,
                       TargetSource targets)
    : fixed_(fixed),
      cfg_(cfg),
      targets_(targets),
      name_(fixed ? skills::skill_name(*fixed) : "SDA") {}

RobotCommand SkillActor::act(const ActorContext& ctx) {
  const auto& f = ctx.frame;
  const auto& self = ctx.self;
  RobotCommand out;
  out.target_pos = self.pos;
  out.target_heading = self.heading;
  if (!f.ball) return out;
  std::optional<skills::Target> target;
  if (targets_ == TargetSource::kPlanner) {
    target = skills::PlannerTargets().target(f, self, cfg_);
  } else {
    target = skills::Target{ctx.pass_target, skills::TargetKind::kPass, std::nullopt};
  }
  if (!target) return out;
  skills::Skill skill;
  if (fixed_ && *fixed_ == skills::Skill::kAlignNonDribbling) {
    // A-not-D alone is the previous CMDragons approach, "purely on alignment" (section
    // 3.1): it kicks once aligned (eq. (1)), whatever E(pt); the paper's conclusion names
    // this, kicking when E was low, as its second major failing.
    const bool aligned = skills::alignment(self, f.ball->pos, target->point, cfg_).aligned;
    skill = aligned ? skills::Skill::kKick : *fixed_;
  } else if (fixed_) {
    // D_R or D_M alone: Algorithm 1 with its one maneuvering skill in every branch that
    // does not kick, so K fires as in the SDA, when E(pt) > delta and A. D_M exists to
    // raise a low E before passing, and the paper's D_R "stalls pushing against T" in
    // EXP1 rather than kicking into the T that blocks the lane.
    auto d = skills::decide(f, self, *target, cfg_);
    if (!d) return out;
    skill = d->skill == skills::Skill::kKick ? skills::Skill::kKick : *fixed_;
  } else {
    auto d = skills::decide(f, self, *target, cfg_);
    if (!d) return out;
    skill = d->skill;
  }
  // Every draw is seeded from (config seed, step, robot): the run is reproducible.
  auto rng = skills::Rng::for_robot(cfg_.seed, steps_++, self.team, self.id);
  const skills::SkillCommand c =
      skills::run_skill(skill, f, self, target->point, cfg_, state_, rng);
  // Follow the skill's path (around the ball, or D_M's ERRT path): head for its first
  // waypoint not yet reached; the pose controller drives straight.
  out.target_pos = c.target_location;
  for (const auto& w : c.path) {
    if ((w - self.pos).norm() > 0.05) {
      out.target_pos = w;
      break;
    }
  }
  out.target_heading = c.target_angle;
  out.velocity = c.velocity;  // D_R's s = omega R, D_M's turn in place
  out.angular_velocity = c.angular_velocity;
  out.dribbler = c.dribbler;
  out.kick_speed = c.kick_speed;
  if (c.kick_speed) {
    // The kicked ball keeps the robot's sideways velocity (kick_velocity): a robot still
    // circling the ball (D_R's s = omega R) sends it off its aim. Arm the kicker only while
    // the ball would leave within A's tolerance, acos(a), of the direction to pt.
    const Eigen::Vector2d h(std::cos(self.heading), std::sin(self.heading));
    const Eigen::Vector2d side(-h.y(), h.x());
    const Eigen::Vector2d v = h * *c.kick_speed + side * side.dot(self.vel);
    const Eigen::Vector2d to_target = target->point - f.ball->pos;
    if (to_target.norm() > 1e-9 && v.norm() > 1e-9 &&
        v.normalized().dot(to_target.normalized()) <= cfg_.align_cos) {
      out.kick_speed.reset();
    }
  }
  out.label = skills::skill_name(skill);
  return out;
}

}  // namespace skillscope::sim
