#include "analyzers/skill_replay.h"

#include "core/skills/alignment.h"
#include "core/skills/sda.h"
#include "core/skills/target.h"

namespace skillscope::analyzers {

skills::KickTarget kick_target(const PassEvent& p) {
  skills::KickTarget k;
  k.time = p.kick.time;
  k.team = p.kick.kicker.team;
  k.robot = p.kick.kicker.id;
  k.target = p.end_position;
  k.shot = p.shot;
  if (p.receiver && p.receiver->team == k.team && p.outcome == PassOutcome::kCompleted) {
    k.receiver = p.receiver->id;
  }
  return k;
}

EpisodeEvaluator make_skill_evaluator(const skills::SkillsConfig& cfg) {
  return [cfg](const world::WorldFrame& f, const PassEvent* pass, PossessionEpisode& e) {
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
    if (pass) {
      const skills::Target t = skills::hindsight_target(f, kick_target(*pass));
      if (auto d = skills::decide(f, r, t, cfg)) {
        e.sda_skill_hindsight = skills::skill_name(d->skill);
        e.e_hindsight = d->evaluation.e;
      }
    }
    e.sda_skill = e.sda_skill_hindsight ? e.sda_skill_hindsight : e.sda_skill_planner;
    e.e_at_start = e.sda_skill_hindsight ? e.e_hindsight : e.e_planner;
  };
}

}  // namespace skillscope::analyzers
