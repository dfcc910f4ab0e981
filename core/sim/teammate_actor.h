// The teammate rho2 of section 4.2: gets open inside a bounded area (the point with the
// widest open passing lane from the ball, re-evaluated periodically) and receives a pass
// (intercepts the ball's line, facing it, dribbler on).
#pragma once

#include <Eigen/Core>

#include "core/sim/actor.h"
#include "core/sim/sim_config.h"

namespace skillscope::sim {

struct TeammateParams {
  Eigen::Vector2d area_min{0.5, -1.5};  // m, the bounded area rho2 moves in
  Eigen::Vector2d area_max{2.5, 1.5};
  double grid_step = 0.25;       // m, candidate points of the area
  double reevaluate = 0.5;       // s between two choices of the open point
  double keep_margin = 0.03;     // rad: keep the current point unless another is this much wider
  double distance_penalty = 0.02;// rad per metre of travel, to prefer nearby points
  // A ball is a pass to receive when it moves faster than this toward rho2 on a line
  // passing within `receive_radius` of it.
  double receive_speed = 0.3;    // m/s
  double receive_radius = 1.0;   // m
  double catch_range = 0.3;      // m: a loose ball this near gets the dribbler running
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
