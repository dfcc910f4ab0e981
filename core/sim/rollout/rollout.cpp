#include "core/sim/rollout/rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/common/angles.h"
#include "core/sim/random.h"
#include "core/sim/rollout/play_rollout.h"
#include "core/sim/rollout/rollout_judge.h"
#include "core/sim/sim_world.h"
#include "core/sim/skill_actor.h"

namespace skillscope::sim {
namespace {

// The rollout is play: the logged referee state (a stop, a set piece) is not replayed.
world::RefereeState running_referee(const world::RefereeState& logged) {
  world::RefereeState r = logged;
  r.known = true;
  r.stage = world::Stage::kNormalFirstHalf;
  r.command = world::Command::kForceStart;
  r.running = true;
  return r;
}

// The field's boundary area, a body's radius in: where the walls let a body stand.
Eigen::Vector2d inside_walls(const Eigen::Vector2d& p, const world::FieldGeometry& f, double r) {
  const Eigen::Vector2d half(f.length / 2 + f.boundary_width - r,
                             f.width / 2 + f.boundary_width - r);
  return p.cwiseMax(-half).cwiseMin(half);
}

// Holds its start pose.
class HoldActor final : public Actor {
 public:
  HoldActor(const Eigen::Vector2d& pos, double heading) : pos_(pos), heading_(heading) {}
  RobotCommand act(const ActorContext&) override {
    RobotCommand c;
    c.target_pos = pos_;
    c.target_heading = heading_;
    c.label = "hold";
    return c;
  }
  std::string_view name() const override { return "hold"; }

 private:
  Eigen::Vector2d pos_;
  double heading_;
};

struct Participant {
  RobotId ref;
  std::unique_ptr<Actor> actor;
  Random rng;
  bool carrier = false;
};

// Opponents of `team` sorted by their distance to the ball (then by id), the nearest first.
std::vector<const world::RobotState*> opponents_by_distance(const world::WorldFrame& f,
                                                            world::TeamColor team) {
  std::vector<const world::RobotState*> out;
  for (const auto& r : f.robots) {
    if (r.team != team) out.push_back(&r);
  }
  const Eigen::Vector2d ball = f.ball->pos;
  std::stable_sort(out.begin(), out.end(), [&](const auto* a, const auto* b) {
    return (a->pos - ball).squaredNorm() < (b->pos - ball).squaredNorm();
  });
  return out;
}

TeammateParams teammate_box(const TeammateParams& base, const Eigen::Vector2d& at,
                            const world::FieldGeometry& field, double radius) {
  TeammateParams tp = base;
  const Eigen::Vector2d half_size = 0.5 * (base.area_max - base.area_min);
  const Eigen::Vector2d lim(field.length / 2 - radius, field.width / 2 - radius);
  tp.area_min = (at - half_size).cwiseMax(-lim).cwiseMin(lim);
  tp.area_max = (at + half_size).cwiseMax(-lim).cwiseMin(lim);
  return tp;
}

}  // namespace

const char* rollout_opponent_name(RolloutOpponent o) {
  switch (o) {
    case RolloutOpponent::kDrive: return "drive";
    case RolloutOpponent::kClear: return "clear";
    case RolloutOpponent::kMix: return "mix";
    case RolloutOpponent::kPlay: return "play";
  }
  return "mix";
}

RolloutParams rollout_params_from(const SimSettings& s) {
  RolloutParams p;
  const ExperimentParams& e = s.experiment;
  p.sim = e.sim;
  p.taker = e.taker;
  p.teammate = e.teammate;
  p.control_dt = e.control_dt;
  p.judge = e.judge;
  p.holder_distance = s.match.yellow_play.holder_distance;
  p.position_jitter = e.position_jitter;
  p.heading_jitter = e.heading_jitter;
  p.yellow_play = s.match.yellow_play;
  p.blue_play = s.match.blue_play;
  p.team = s.match.team;
  p.truth = s.match.truth;
  p.match_control_dt = s.match.control_dt;
  return p;
}

std::optional<std::string> why_not_rolled_out(const RolloutStart& start) {
  if (!start.frame.ball) return "no ball in the frame";
  if (!start.frame.robot(start.carrier.team, start.carrier.id)) return "carrier not seen";
  return std::nullopt;
}

bool can_roll_out(const RolloutStart& start) {
  return start.frame.ball.has_value() &&
         start.frame.robot(start.carrier.team, start.carrier.id).has_value();
}

void place_start(SimWorld& world, const RolloutStart& start, const RolloutParams& p,
                 std::uint64_t seed, std::uint64_t index) {
  const world::WorldFrame& f = start.frame;
  const world::FieldGeometry& field = f.field;
  Random jitter = Random::stream(seed, index, Stream::kRolloutJitter);
  auto moved = [&](const Eigen::Vector2d& at) {
    const double a = p.position_jitter;
    return Eigen::Vector2d(at.x() + jitter.uniform(-a, a), at.y() + jitter.uniform(-a, a));
  };
  for (const auto& r : f.robots) {
    const RobotId ref{r.team, r.id};
    const Eigen::Vector2d pos = moved(r.pos);
    const double heading = r.heading + jitter.uniform(-p.heading_jitter, p.heading_jitter);
    world.add_robot(ref, inside_walls(pos, field, p.sim.robot.radius), heading);
    world.set_robot_velocity(ref, r.vel, r.omega);
  }
  world.place_ball(inside_walls(moved(f.ball->pos), field, p.sim.ball.radius), f.ball->vel);
}

RolloutResult run_rollout(const RolloutStart& start, const skills::SkillsConfig& skills,
                          const RolloutParams& p, std::uint64_t seed, std::uint64_t index) {
  if (p.opponent == RolloutOpponent::kPlay) return run_play_rollout(start, skills, p, seed, index);
  const world::WorldFrame& f = start.frame;
  const world::FieldGeometry& field = f.field;
  SimWorld world(p.sim, field);
  place_start(world, start, p, seed, index);
  world.set_referee(running_referee(f.referee));

  skills::SkillsConfig sk = skills;
  sk.seed =
      stream_seed(seed, index, Stream::kRolloutSkills);  // the same ERRT draws for every variant
  Random draws = Random::stream(seed, index, Stream::kRolloutTakers);
  const world::TeamColor team = start.carrier.team;
  const auto pressing = opponents_by_distance(f, team);
  std::vector<Participant> cast;
  std::uint64_t slot = 0;
  for (const auto& r : f.robots) {
    const RobotId ref{r.team, r.id};
    Participant c{ref, nullptr, Random::stream(seed, index, Stream::kRolloutActor, slot++)};
    if (ref == start.carrier) {
      c.actor = std::make_unique<SkillActor>(std::nullopt, sk, SkillActor::TargetSource::kPlanner);
      c.carrier = true;
    } else if (r.team == team) {
      c.actor = std::make_unique<TeammateActor>(
          p.sim, teammate_box(p.teammate, r.pos, field, p.sim.robot.radius));
    } else {
      const auto rank = std::find(pressing.begin(), pressing.end(), &r) - pressing.begin();
      if (rank < p.pressers) {
        const bool drive = p.opponent == RolloutOpponent::kDrive ||
                           (p.opponent == RolloutOpponent::kMix && draws.chance(0.5));
        c.actor = std::make_unique<TakerActor>(
            drive ? TakerMode::kDriveToBall : TakerMode::kClearBall, p.sim, p.taker);
      } else {
        c.actor = std::make_unique<HoldActor>(r.pos, r.heading);
      }
    }
    cast.push_back(std::move(c));
  }

  RolloutJudge judge(p, team);
  const auto steps_per_control = std::max<long>(1, std::lround(p.control_dt / p.sim.physics_dt));
  std::optional<world::RolloutEnd> end;
  while (!end) {
    const world::WorldFrame now = world.frame();
    for (Participant& c : cast) {
      const auto self = world.robot(c.ref);
      RobotCommand cmd;
      if (c.carrier && judge.in_flight_from(c.ref)) {
        cmd.target_pos = self->pos;  // its pass is on the way: it watches
        cmd.target_heading = self->heading;
        cmd.label = "watch";
      } else {
        const Eigen::Vector2d pt = c.carrier ? field.goal_center(1) : now.ball->pos;
        const ActorContext ctx{now, *self, pt, world.time(), c.rng};
        cmd = c.actor->act(ctx);
      }
      world.set_command(c.ref, cmd);
    }
    for (long i = 0; i < steps_per_control && !end; ++i) {
      world.step();
      end = judge.update(world, world.take_events());
    }
  }
  RolloutResult out;
  out.end = *end;
  out.at_horizon = world.time() >= p.horizon - 1e-9;
  out.duration = world.time();
  out.kicks = judge.kicks();
  out.physics_steps = world.steps();
  return out;
}

}  // namespace skillscope::sim
