#include "core/skills/target.h"

#include <algorithm>

#include "core/skills/pass_evaluation.h"

namespace skillscope::skills {

const char* target_kind_name(TargetKind k) {
  switch (k) {
    case TargetKind::kPass: return "pass";
    case TargetKind::kShot: return "shot";
    case TargetKind::kPoint: return "point";
  }
  return "point";
}

std::optional<Target> PlannerTargets::target(const world::WorldFrame& frame,
                                             const world::RobotState& rho,
                                             const SkillsConfig& cfg) const {
  if (!frame.ball) return std::nullopt;
  const Vec2 ball = frame.ball->pos;
  PassEvaluation best_ev = evaluate_shot(frame, rho.team, ball, cfg);
  Target best{best_ev.aim_point, TargetKind::kShot, std::nullopt};
  double best_e = best_ev.e;
  // No pass into the own defence area: its receiver is the keeper, and a pass it misses
  // rolls toward the own goal.
  const int own_side = -attacked_goal_side(frame, rho.team);
  for (const auto& r : frame.robots) {
    if (r.team != rho.team || r.id == rho.id) continue;
    if (frame.field.in_defense_area(r.pos, own_side, cfg.robot_radius)) continue;
    PassEvaluation ev = evaluate_pass(frame, rho.team, ball, r.pos, cfg);
    if (ev.e > best_e) {
      best_e = ev.e;
      best = {r.pos, TargetKind::kPass, r.id};
      best_ev = std::move(ev);
    }
  }
  best.scored = ScoredOn{std::move(best_ev), frame.index, frame.time};
  return best;
}

HindsightTargets::HindsightTargets(std::vector<KickTarget> kicks, Duration horizon)
    : kicks_(std::move(kicks)), horizon_(horizon) {
  std::stable_sort(kicks_.begin(), kicks_.end(),
                   [](const KickTarget& a, const KickTarget& b) { return a.time < b.time; });
}

std::optional<Target> HindsightTargets::target(const world::WorldFrame& frame,
                                               const world::RobotState& rho,
                                               const SkillsConfig& /*cfg*/) const {
  auto it = std::lower_bound(kicks_.begin(), kicks_.end(), frame.time,
                             [](const KickTarget& k, Timestamp t) { return k.time < t; });
  if (it == kicks_.end() || it->time - frame.time > horizon_) return std::nullopt;
  // The next kick was someone else's: rho lost the ball first, so it had no target.
  if (it->team != rho.team || it->robot != rho.id) return std::nullopt;
  return hindsight_target(frame, *it);
}

Target hindsight_target(const world::WorldFrame& frame, const KickTarget& kick) {
  const int side = attacked_goal_side(frame, kick.team);
  if (kick.shot || in_goal_mouth(frame.field, side, kick.target)) {
    return Target{kick.target, TargetKind::kShot, std::nullopt};
  }
  return Target{kick.target, kick.receiver ? TargetKind::kPass : TargetKind::kPoint, kick.receiver};
}

}  // namespace skillscope::skills
