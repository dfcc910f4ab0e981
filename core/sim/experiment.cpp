#include "core/sim/experiment.h"

#include <cmath>

#include "core/common/angles.h"
#include "core/sim/ball_dynamics.h"
#include "core/sim/random.h"

namespace skillscope::sim {
namespace {}

const char* experiment_name(Experiment e) { return e == Experiment::kExp1 ? "exp1" : "exp2"; }

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kSuccess: return "success";
    case Outcome::kSteal: return "steal";
    case Outcome::kOutOfBounds: return "out_of_bounds";
    case Outcome::kTimeout: return "timeout";
  }
  return "unknown";
}

StartLayout start_layout(const EpisodeSpec& spec, const ExperimentParams& p) {
  Random rng = Random::stream(spec.seed, spec.episode, Stream::kStartLayout);
  auto jitter = [&](double a) { return Eigen::Vector2d(rng.uniform(-a, a), rng.uniform(-a, a)); };
  StartLayout s;
  s.ball = p.ball_start;
  if (spec.experiment == Experiment::kExp1) {
    s.rho = s.ball - Eigen::Vector2d(p.rho_distance_exp1, 0);
    s.rho_heading = 0;  // faces the ball and T
  } else {
    s.rho = s.ball + Eigen::Vector2d(contact_distance(p.sim.robot, p.sim.ball) + p.rho_gap_exp2, 0);
    s.rho_heading = kPi;  // faces away from T, the ball at its dribbler
  }
  s.taker = s.ball + Eigen::Vector2d(spec.d_T, 0);
  s.taker_heading = kPi;  // faces the ball
  const TeammateParams& t = p.teammate;
  s.rho2 = Eigen::Vector2d(t.area_min.x(), 0.5 * (t.area_min.y() + t.area_max.y()));
  s.rho2_heading = kPi;

  s.ball += jitter(p.position_jitter);
  s.rho += jitter(p.position_jitter);
  s.taker += jitter(p.position_jitter);
  s.rho2 += jitter(p.teammate_jitter);
  s.rho2 = s.rho2.cwiseMax(t.area_min).cwiseMin(t.area_max);
  s.rho_heading += rng.uniform(-p.heading_jitter, p.heading_jitter);
  s.taker_heading += rng.uniform(-p.heading_jitter, p.heading_jitter);
  return s;
}

std::optional<Outcome> EpisodeJudge::update(const SimWorld& world,
                                            const std::vector<BallEvent>& events) {
  const double now = world.time();
  const world::BallState ball = world.ball();
  const auto rho2 = world.robot(kRho2);
  for (const BallEvent& e : events) {
    if (e.kind == BallEventKind::kKick) {
      pass_in_flight_ =
          e.robot == kRho && rho2 && (rho2->pos - ball.pos).norm() >= p_.min_pass_distance;
      if (pass_in_flight_) pass_time_ = e.time;
    }
    if (e.kind == BallEventKind::kTouch && e.robot == kRho2 && pass_in_flight_ && rho2 &&
        receives(*rho2, ball.pos, p_.judge)) {
      return Outcome::kSuccess;
    }
    // Anyone else touching the ball ends the pass in flight (rho's own face right after
    // its kick does not).
    const bool kicker_contact =
        e.robot == kRho && pass_time_ && e.time - *pass_time_ < p_.judge.own_contact_time;
    if (e.kind == BallEventKind::kTouch && !(e.robot == kRho2) && !kicker_contact) {
      pass_in_flight_ = false;
    }
  }
  if (pass_in_flight_) {
    for (const RobotId& r : world.ball_on_dribbler()) {
      if (r == kRho2) return Outcome::kSuccess;
    }
  }
  if (ball_out_of_field(ball.pos, p_.field, p_.sim.ball.radius)) return Outcome::kOutOfBounds;
  const auto taker = world.robot(kTaker);
  const auto taker_distance =
      taker ? std::optional<double>((taker->pos - ball.pos).norm()) : std::nullopt;
  if (steal_.update(now, taker_distance)) return Outcome::kSteal;
  if (now >= p_.timeout - 1e-9) return Outcome::kTimeout;
  return std::nullopt;
}

}  // namespace skillscope::sim
