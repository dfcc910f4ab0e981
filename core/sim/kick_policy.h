// The baseline passer policy "kick": line up behind the ball toward the pass target and
// kick at once, whatever the opponents do. A legitimate (if naive) approach to compare
// the skills engine's approaches against.
#pragma once

#include "core/motion/ball_model.h"
#include "core/sim/actor.h"
#include "core/sim/ball_approach.h"
#include "core/sim/sim_config.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct KickPolicyParams {
  // Defaults: config::KickPolicyConfig (proto/skillscope_sim.proto), their single source.
  static const config::KickPolicyConfig& proto_defaults() {
    return config::KickPolicyConfig::default_instance();
  }
  // m/s the ball should still have at the target
  double arrival_speed = proto_defaults().arrival_speed();
  ApproachParams approach;
};

class KickPolicy : public Actor {
 public:
  KickPolicy(const SimParams& sim, const KickPolicyParams& p = {});
  RobotCommand act(const ActorContext& ctx) override;
  std::string_view name() const override { return "kick"; }

 private:
  SimParams sim_;
  KickPolicyParams p_;
  motion::BallModel ball_model_;
};

}  // namespace skillscope::sim
