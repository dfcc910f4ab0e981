#include "core/skills/sda.h"

namespace skillscope::skills {

const char* sda_branch_reason(SdaBranch b) {
  switch (b) {
    case SdaBranch::kLowSuccess: return "E<=delta";
    case SdaBranch::kAligned: return "aligned";
    case SdaBranch::kThreat: return "threat";
    case SdaBranch::kNoThreat: return "no_threat";
  }
  return "?";
}

// Algorithm 1.
Skill sda(double e, bool aligned, bool threat, double delta, SdaBranch* branch) {
  SdaBranch b;
  Skill s;
  if (e <= delta) {
    b = SdaBranch::kLowSuccess;  // low success probability: move the ball to target location
    s = Skill::kDribbleMove;
  } else if (aligned) {
    b = SdaBranch::kAligned;  // kick if aligned
    s = Skill::kKick;
  } else if (threat) {
    b = SdaBranch::kThreat;  // dribble the ball before an opponent steals it
    s = Skill::kDribbleRotate;
  } else {
    b = SdaBranch::kNoThreat;  // we have time to align nicely
    s = Skill::kAlignNonDribbling;
  }
  if (branch) *branch = b;
  return s;
}

Skill restrict_skill(Skill s, const world::WorldFrame& frame, world::TeamColor team,
                     const SkillsConfig& cfg) {
  if (cfg.kick_only) return Skill::kKick;
  const bool dribbling = s == Skill::kDribbleRotate || s == Skill::kDribbleMove;
  if (!cfg.dribble_offensive_half_only || !dribbling || !frame.ball) return s;
  const bool offensive = attacked_goal_side(frame, team) * frame.ball->pos.x() > 0;
  return offensive ? s : Skill::kAlignNonDribbling;
}

PassEvaluation evaluate_target(const world::WorldFrame& frame, const world::RobotState& rho,
                               const Target& target, const SkillsConfig& cfg) {
  const Vec2 ball = frame.ball ? frame.ball->pos : rho.pos;
  if (target.kind == TargetKind::kShot) return evaluate_shot(frame, rho.team, ball, cfg);
  return evaluate_pass(frame, rho.team, ball, target.point, cfg);
}

std::optional<Decision> decide(const world::WorldFrame& frame, const world::RobotState& rho,
                               const Target& target, const SkillsConfig& cfg) {
  if (!frame.ball) return std::nullopt;
  const Vec2 ball = frame.ball->pos;
  Decision d;
  d.target = target;
  const bool scored_here = target.scored && target.scored->frame_index == frame.index &&
                           target.scored->frame_time == frame.time;
  d.evaluation = scored_here ? target.scored->evaluation : evaluate_target(frame, rho, target, cfg);
  d.target.scored.reset();  // the decision carries its evaluation itself
  // A shot's pt is where E aims it.
  if (target.kind == TargetKind::kShot) d.target.point = d.evaluation.aim_point;
  d.alignment = alignment(rho, ball, d.target.point, cfg);
  d.threat = possession_threat(frame, rho, ball, cfg);
  const Skill chosen =
      sda(d.evaluation.e, d.alignment.aligned, d.threat.threat, cfg.delta, &d.branch);
  d.skill = restrict_skill(chosen, frame, rho.team, cfg);
  d.restricted = d.skill != chosen;
  return d;
}

}  // namespace skillscope::skills
