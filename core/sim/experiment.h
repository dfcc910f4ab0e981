// The passing-with-marking experiments of the paper's section 4.2 (EXP1, EXP2): roles,
// start layouts, success and failure, and the tunables of the domain.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/judging.h"
#include "core/sim/kick_policy.h"
#include "core/sim/sim_config.h"
#include "core/sim/sim_world.h"
#include "core/sim/taker_actor.h"
#include "core/sim/teammate_actor.h"
#include "core/world/field_geometry.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

// EXP1: rho faces the ball and T, and T blocks the first pass (Fig. 8).
// EXP2: rho faces away from T with the ball at its dribbler (Fig. 9).
enum class Experiment { kExp1, kExp2 };
const char* experiment_name(Experiment e);

enum class Outcome { kSuccess, kSteal, kOutOfBounds, kTimeout };
const char* outcome_name(Outcome o);

// The robots of the domain: rho and rho2 play blue, the taker T yellow.
inline constexpr RobotId kRho{world::TeamColor::kBlue, 0};
inline constexpr RobotId kRho2{world::TeamColor::kBlue, 1};
inline constexpr RobotId kTaker{world::TeamColor::kYellow, 0};

struct ExperimentParams {
  // Defaults: config::ExperimentConfig (proto/skillscope_sim.proto), their single source.
  static const config::ExperimentConfig& proto_defaults() {
    return config::ExperimentConfig::default_instance();
  }
  SimParams sim;
  world::FieldGeometry field;  // 9 x 6 m; the ball is out once it crosses the field lines
  // m
  Eigen::Vector2d ball_start{proto_defaults().ball_start_x(), proto_defaults().ball_start_y()};
  // m, rho's centre to the ball, facing it (EXP1)
  double rho_distance_exp1 = proto_defaults().rho_distance_exp1();
  double rho_gap_exp2 = proto_defaults().rho_gap_exp2();  // m, ball to rho's face (EXP2)
  // Random start perturbations, uniform in [-x, x] per coordinate.
  double position_jitter = proto_defaults().position_jitter();    // m, rho, T and the ball
  double heading_jitter = proto_defaults().heading_jitter_rad();  // rad (2 deg), rho and T
  double teammate_jitter = proto_defaults().teammate_jitter();    // m, rho2 inside its area
  double control_dt = proto_defaults().control_dt();              // s: actors run at 100 Hz
  double timeout = proto_defaults().timeout();                    // s without a result: a failure
  // The steal, reception and own-contact rules, shared with the rollouts (judging.h).
  JudgeParams judge;
  // m: a kick from nearer to rho2 is a touch, not a pass
  double min_pass_distance = proto_defaults().min_pass_distance();
  // Ball speed at rho2 of the passes the passer is told to lead rho2 for (the skills'
  // receive_speed): pt is rho2's position plus its velocity times that pass's travel time.
  double pass_arrival_speed = proto_defaults().pass_arrival_speed();  // m/s
  TakerParams taker;
  KickPolicyParams kick_policy;  // the baseline passer "kick"
  TeammateParams teammate;       // rho2 starts at the centre of its area's near edge
};

struct EpisodeSpec {
  Experiment experiment = Experiment::kExp1;
  TakerMode opponent = TakerMode::kDriveToBall;
  double d_T = 0.26;  // m, T's centre to the ball at the start
  std::uint64_t seed = 1;
  std::uint64_t episode = 0;
};

struct StartLayout {
  Eigen::Vector2d ball, rho, taker, rho2;
  double rho_heading = 0, taker_heading = 0, rho2_heading = 0;
};

// The perturbed start of one episode, drawn from (seed, episode).
StartLayout start_layout(const EpisodeSpec& spec, const ExperimentParams& p);

// Judges an episode step by step: success, steal, out of bounds, timeout.
class EpisodeJudge {
 public:
  explicit EpisodeJudge(const ExperimentParams& p) : p_(p), steal_(p.judge, p.sim) {}
  // Call after every physics step with the events of that step.
  std::optional<Outcome> update(const SimWorld& world, const std::vector<BallEvent>& events);
  std::optional<double> pass_time() const { return pass_time_; }        // rho's last kick
  std::optional<double> steal_start() const { return steal_.start(); }  // T's contact began

 private:
  const ExperimentParams& p_;
  StealTimer steal_;
  std::optional<double> pass_time_;
  bool pass_in_flight_ = false;
};

}  // namespace skillscope::sim
