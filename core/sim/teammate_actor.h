// The teammate rho2 of section 4.2: gets open inside a bounded area (the point with the
// widest open passing lane from the ball, re-evaluated periodically) and receives a pass
// (intercepts the ball's line, facing it, dribbler on).
#pragma once

#include <Eigen/Core>

#include "core/sim/actor.h"
#include "core/sim/sim_config.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct TeammateParams {
  // Defaults: config::TeammateConfig (proto/skillscope_sim.proto), their single source.
  static const config::TeammateConfig& proto_defaults() {
    return config::TeammateConfig::default_instance();
  }
  // m, the bounded area rho2 moves in
  Eigen::Vector2d area_min{proto_defaults().area_min_x(), proto_defaults().area_min_y()};
  Eigen::Vector2d area_max{proto_defaults().area_max_x(), proto_defaults().area_max_y()};
  double grid_step = proto_defaults().grid_step();    // m, candidate points of the area
  double reevaluate = proto_defaults().reevaluate();  // s between two choices of the open point
  // rad: keep the current point unless another is this much wider
  double keep_margin = proto_defaults().keep_margin_rad();
  // rad per metre of travel, to prefer nearby points
  double distance_penalty = proto_defaults().distance_penalty_rad();
  // A ball is a pass to receive when it moves faster than this toward rho2 on a line
  // passing within `receive_radius` of it.
  double receive_speed = proto_defaults().receive_speed();    // m/s
  double receive_radius = proto_defaults().receive_radius();  // m
  // m: a loose ball this near gets the dribbler running
  double catch_range = proto_defaults().catch_range();
};

class TeammateActor : public Actor {
 public:
  TeammateActor(const SimParams& sim, const TeammateParams& p = {}) : sim_(sim), p_(p) {}
  RobotCommand act(const ActorContext& ctx) override;
  std::string_view name() const override { return "teammate"; }

  // Best point of the area for a pass from `ball` given the opponents, and its clearance.
  Eigen::Vector2d open_point(const ActorContext& ctx, const Eigen::Vector2d& ball,
                             double* clearance = nullptr) const;

 private:
  bool pass_incoming(const ActorContext& ctx) const;

  SimParams sim_;
  TeammateParams p_;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  double last_choice_ = -1e9;
  bool has_target_ = false;
};

}  // namespace skillscope::sim
