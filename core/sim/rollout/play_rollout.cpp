#include "core/sim/rollout/play_rollout.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/sim/match/match_referee.h"
#include "core/sim/random.h"
#include "core/sim/rollout/possession_judge.h"

namespace skillscope::sim {
namespace {
constexpr std::uint64_t kTeamsSlot = 1u << 16;
}  // namespace

RolloutResult run_play_rollout(const RolloutStart& start, const skills::SkillsConfig& skills,
                               const RolloutParams& p, std::uint64_t seed, std::uint64_t index) {
  const world::WorldFrame& f = start.frame;
  SimWorld world(p.sim, f.field);
  place_start(world, start, p, seed, index);
  MatchReferee referee(f.field, MatchRules{});
  referee.resume(f.referee);
  world.set_referee(referee.state());

  const world::TeamColor mine = start.carrier.team;
  const world::TeamColor theirs =
      mine == world::TeamColor::kBlue ? world::TeamColor::kYellow : world::TeamColor::kBlue;
  // The skills' draws (ERRT) and the teams' (pressing, supporters) follow the rollout's
  // pair (seed, index): the same for every variant.
  // (The actors' stream beyond every robot slot: the older model's actors take slots 0..n-1.)
  const std::uint64_t team_seed = stream_seed(seed, index, Stream::kRolloutActor, kTeamsSlot);
  std::vector<TeamController> teams;
  int attack_side = 1;
  for (const world::TeamColor c : {mine, theirs}) {
    TeamLayout layout = frame_layout(f, c);
    if (c == mine) {
      layout.carrier = start.carrier.id;
      attack_side = layout.side;
    }
    skills::SkillsConfig sk = c == mine ? skills : p.opponent_skills;
    sk.seed = mix_seed(stream_seed(seed, index, Stream::kRolloutSkills), static_cast<int>(c));
    TeamParams tp = p.team;
    tp.play = c == world::TeamColor::kYellow ? p.yellow_play : p.blue_play;
    teams.emplace_back(c, layout, p.sim, sk, f.field, team_seed, tp);
  }

  PossessionJudgeParams jp;
  jp.truth = p.truth;
  jp.horizon = p.horizon;
  jp.holder_distance = p.holder_distance;
  jp.ball_radius = p.sim.ball.radius;
  PossessionJudge judge(jp, mine, attack_side);
  const auto steps_per_control =
      std::max<long>(1, std::lround(p.match_control_dt / p.sim.physics_dt));
  std::optional<world::RolloutEnd> end;
  while (!end) {
    const world::WorldFrame now = world.frame();
    const double t = world.time();
    for (auto& team : teams) {
      for (const auto& [ref, cmd] : team.control(now, referee, t)) world.set_command(ref, cmd);
    }
    for (long i = 0; i < steps_per_control && !end; ++i) {
      world.step();
      end = judge.update(world, world.take_events());
    }
  }
  RolloutResult out;
  out.end = *end;
  out.at_horizon = world.time() >= p.horizon - 1e-9;
  out.scored = judge.scored();
  out.duration = world.time();
  out.kicks = judge.kicks();
  out.physics_steps = world.steps();
  return out;
}

}  // namespace skillscope::sim
