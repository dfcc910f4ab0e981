// Judges a counterfactual rollout step by step (docs/compare.md, "Rollouts"): a pass of the
// carrier's team received by a teammate completes it; an opponent intercepting a pass,
// kicking the ball away or holding it for steal_time loses it; the ball beyond the field
// lines is out; at the horizon the team keeps the ball when its robot is the nearest to it
// and within holder_distance, else the rollout timed out.
#pragma once

#include <optional>
#include <vector>

#include "core/sim/judging.h"
#include "core/sim/rollout/rollout.h"
#include "core/sim/sim_world.h"

namespace skillscope::sim {

class RolloutJudge {
 public:
  RolloutJudge(const RolloutParams& p, world::TeamColor team)
      : p_(p), team_(team), steal_(p.judge, p.sim) {}
  // Call after every physics step with the events of that step.
  std::optional<world::RolloutEnd> update(const SimWorld& world,
                                          const std::vector<BallEvent>& events);
  // A pass kicked by `robot` is still on its way.
  bool in_flight_from(const RobotId& robot) const { return kicker_ && *kicker_ == robot; }
  int kicks() const { return kicks_; }

 private:
  std::optional<world::RolloutEnd> on_event(const SimWorld& world, const BallEvent& e);

  const RolloutParams& p_;
  world::TeamColor team_;
  std::optional<RobotId> kicker_;  // of the pass in flight
  double kick_time_ = 0;
  StealTimer steal_;
  int kicks_ = 0;
};

}  // namespace skillscope::sim
