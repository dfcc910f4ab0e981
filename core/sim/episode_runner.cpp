#include "core/sim/episode_runner.h"

#include <cmath>

#include "core/motion/ball_model.h"
#include "core/sim/random.h"
#include "core/sim/taker_actor.h"
#include "core/sim/teammate_actor.h"

namespace skillscope::sim {
namespace {

world::RefereeState running_referee() {
  world::RefereeState r;
  r.known = true;
  r.stage = world::Stage::kNormalFirstHalf;
  r.command = world::Command::kForceStart;
  r.command_counter = 1;
  r.running = true;
  r.blue.name = "passer";
  r.yellow.name = "taker";
  return r;
}

// pt: where rho2 will be when a pass kicked now reaches it, its position plus its
// velocity times the ball's travel time (a lead pass), kept inside its area. A pass at
// rho2's present position misses a receiver running across the lane, which cannot turn
// back in the ball's travel time.
Eigen::Vector2d lead_point(const SimWorld& world, const ExperimentParams& p) {
  const world::RobotState rho2 = *world.robot(kRho2);
  const Eigen::Vector2d ball = world.ball().pos;
  const double d = (rho2.pos - ball).norm();
  const motion::BallModel model{p.sim.ball.acc_slide, p.sim.ball.acc_roll, p.sim.ball.k_switch};
  const double v0 = model.kick_speed_for(d, p.pass_arrival_speed, p.sim.kicker.max_speed);
  const double t = model.time_to_distance(v0, d).value_or(0.0);
  const TeammateParams& area = p.teammate;
  return (rho2.pos + rho2.vel * t).cwiseMax(area.area_min).cwiseMin(area.area_max);
}

struct Participant {
  RobotId ref;
  Actor* actor;
  Random rng;
};

}  // namespace

EpisodeResult run_episode(const EpisodeSpec& spec, Actor& rho_policy, const ExperimentParams& p,
                          EpisodeObserver* observer) {
  const StartLayout start = start_layout(spec, p);
  SimWorld world(p.sim, p.field);
  world.add_robot(kRho, start.rho, start.rho_heading);
  world.add_robot(kRho2, start.rho2, start.rho2_heading);
  world.add_robot(kTaker, start.taker, start.taker_heading);
  world.place_ball(start.ball);
  world.set_referee(running_referee());

  TakerActor taker(spec.opponent, p.sim, p.taker);
  TeammateActor teammate(p.sim, p.teammate);
  std::vector<Participant> cast = {
      {kRho, &rho_policy, Random::stream(spec.seed, spec.episode, Stream::kRho)},
      {kRho2, &teammate, Random::stream(spec.seed, spec.episode, Stream::kRho2)},
      {kTaker, &taker, Random::stream(spec.seed, spec.episode, Stream::kTaker)}};

  EpisodeResult result;
  result.spec = spec;
  EpisodeJudge judge(p);
  if (observer) observer->on_start(world, spec);
  const auto steps_per_control = std::max<long>(1, std::lround(p.control_dt / p.sim.physics_dt));
  std::optional<Outcome> outcome;
  std::vector<std::pair<RobotId, RobotCommand>> commands;
  while (!outcome) {
    const world::WorldFrame frame = world.frame();
    const Eigen::Vector2d pass_target = lead_point(world, p);
    commands.clear();
    for (Participant& c : cast) {
      const auto self = world.robot(c.ref);
      const ActorContext ctx{frame, *self, pass_target, world.time(), c.rng};
      commands.emplace_back(c.ref, c.actor->act(ctx));
      world.set_command(c.ref, commands.back().second);
    }
    if (observer) observer->on_control(world, commands);
    for (long i = 0; i < steps_per_control && !outcome; ++i) {
      world.step();
      std::vector<BallEvent> events = world.take_events();
      outcome = judge.update(world, events);
      if (observer) observer->on_step(world, events);
      result.events.insert(result.events.end(), events.begin(), events.end());
    }
  }
  result.outcome = *outcome;
  result.duration = world.time();
  result.pass_time = judge.pass_time();
  result.steal_start = judge.steal_start();
  result.physics_steps = world.steps();
  if (observer) observer->on_end(world, result);
  return result;
}

CellResult run_cell(Experiment experiment, TakerMode opponent, double d_T, int episodes,
                    std::uint64_t seed, const PolicyFactory& policy, const ExperimentParams& p,
                    EpisodeObserver* observer) {
  CellResult cell;
  for (int i = 0; i < episodes; ++i) {
    EpisodeSpec spec{experiment, opponent, d_T, seed, static_cast<std::uint64_t>(i)};
    std::unique_ptr<Actor> rho = policy(p);
    EpisodeResult r = run_episode(spec, *rho, p, observer);
    ++cell.episodes;
    switch (r.outcome) {
      case Outcome::kSuccess: ++cell.successes; break;
      case Outcome::kSteal: ++cell.steals; break;
      case Outcome::kOutOfBounds: ++cell.out_of_bounds; break;
      case Outcome::kTimeout: ++cell.timeouts; break;
    }
    cell.results.push_back(std::move(r));
  }
  return cell;
}

}  // namespace skillscope::sim
