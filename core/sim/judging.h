// The judging rules that the passing-with-marking experiment (EpisodeJudge, section 4.2)
// and the counterfactual rollouts (RolloutJudge, docs/compare.md) share, with their one
// parameter set: an opponent steals the ball by keeping it within reach for steal_time; a
// pass is received by a touch within receive_bearing of the receiver's heading (or the
// ball on its dribbler); the ball is out once it crosses the field lines.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/sim/sim_config.h"
#include "core/world/field_geometry.h"
#include "core/world/world_frame.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct JudgeParams {
  // Defaults: config::ExperimentConfig (proto/skillscope_sim.proto), their single source.
  static const config::ExperimentConfig& proto_defaults() {
    return config::ExperimentConfig::default_instance();
  }
  double steal_time = proto_defaults().steal_time();  // s, paper: T holds the ball this long
  // m beyond robot radius + ball radius
  double steal_tolerance = proto_defaults().steal_tolerance();
  // s: the kicker's face touching its own kick right after it is no touch
  double own_contact_time = proto_defaults().own_contact_time();
  // rad (60 deg): widest touch bearing off the receiver's heading that receives a pass
  double receive_bearing = proto_defaults().receive_bearing_rad();
};

// The judging parameters of the experiment config part.
JudgeParams judge_params_from(const config::ExperimentConfig& e);

// The ball has left the field: its centre beyond a field line by more than its radius.
bool ball_out_of_field(const Eigen::Vector2d& ball, const world::FieldGeometry& field,
                       double ball_radius);

// `receiver` touching the ball at `ball` receives it: the ball lies within receive_bearing
// of its heading (a touch anywhere else deflects it).
bool receives(const world::RobotState& receiver, const Eigen::Vector2d& ball, const JudgeParams& p);

// The steal rule: an opponent within reach of the ball (robot radius + ball radius +
// steal_tolerance) for steal_time without a break.
class StealTimer {
 public:
  StealTimer(const JudgeParams& p, const SimParams& sim)
      : reach_(sim.robot.radius + sim.ball.radius + p.steal_tolerance), time_(p.steal_time) {}
  // After every step: `distance` of the nearest opponent to the ball (nullopt: none).
  // True once the ball has been within reach for steal_time.
  bool update(double now, std::optional<double> distance);
  // When the current contact began, if one is going on.
  std::optional<double> start() const { return start_; }

 private:
  double reach_, time_;
  std::optional<double> start_;
};

}  // namespace skillscope::sim
