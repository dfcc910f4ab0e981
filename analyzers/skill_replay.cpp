#include "analyzers/skill_replay.h"

#include <cmath>

#include "core/skills/alignment.h"
#include "core/skills/sda.h"
#include "core/skills/target.h"

namespace skillscope::analyzers {
namespace {

std::optional<skills::Target> hindsight_target(const PossessionEpisode& e, const world::WorldFrame& f) {
  if (!e.pass) return std::nullopt;
  skills::Target t;
  const PassEvent& p = *e.pass;
  if (p.shot) {
    t.kind = skills::TargetKind::kShot;
    // The goal the kick was aimed at: the one in its direction.
    const int side = std::cos(p.kick.direction) > 0 ? 1 : -1;
    t.point = f.field.goal_center(side);
    return t;
  }
  t.kind = skills::TargetKind::kPass;
  t.point = p.end_position;
  if (p.receiver && p.receiver->team == e.robot.team) t.receiver = p.receiver->id;
  return t;
}

}  // namespace

EpisodeEvaluator make_skill_evaluator(const skills::SkillsConfig& cfg) {
  return [cfg](const world::WorldFrame& f, PossessionEpisode& e) {
    auto rho = f.robot(e.robot.team, e.robot.id);
    if (!rho || !f.ball) return;
    const world::RobotState& r = **rho;
    const auto threat = skills::possession_threat(f, r, f.ball->pos, cfg);
    e.threat_at_start = threat.threat;
    e.d_rho_at_start = threat.d_rho;
    e.d_t_at_start = threat.d_t;
    if (auto t = skills::PlannerTargets().target(f, r, cfg)) {
      if (auto d = skills::decide(f, r, *t, cfg)) {
        e.sda_skill_planner = skills::skill_name(d->skill);
        e.e_planner = d->evaluation.e;
      }
    }
    if (auto t = hindsight_target(e, f)) {
      if (auto d = skills::decide(f, r, *t, cfg)) {
        e.sda_skill_hindsight = skills::skill_name(d->skill);
        e.e_hindsight = d->evaluation.e;
      }
    }
    e.sda_skill = e.sda_skill_hindsight ? e.sda_skill_hindsight : e.sda_skill_planner;
    e.e_at_start = e.sda_skill_hindsight ? e.e_hindsight : e.e_planner;
  };
}

}  // namespace skillscope::analyzers
