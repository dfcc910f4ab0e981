// The taker T of the paper's passing-with-marking domain (section 4.2): drive-to-ball heads
// for the ball and tries to take it; clear-ball goes to a side of the ball and kicks it
// out of bounds.
#pragma once

#include "core/sim/actor.h"
#include "core/sim/ball_approach.h"
#include "core/sim/sim_config.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

enum class TakerMode { kDriveToBall, kClearBall };
const char* taker_mode_name(TakerMode m);

struct TakerParams {
  // Defaults: config::TakerConfig (proto/skillscope_sim.proto), their single source.
  static const config::TakerConfig& proto_defaults() { return config::TakerConfig::default_instance(); }
  // m, centre-to-ball distance below which the dribbler runs
  double dribbler_range = proto_defaults().dribbler_range();
  // m/s, the rules' maximum: the ball should leave the field
  double clear_kick_speed = proto_defaults().clear_kick_speed();
  // m, how much cheaper another line must be to switch
  double side_hysteresis = proto_defaults().side_hysteresis();
  // drive-to-ball: round, not through, a robot on the way to the ball
  bool drive_around_robots = proto_defaults().drive_around_robots();
  ApproachParams approach;
};

class TakerActor : public Actor {
 public:
  TakerActor(TakerMode mode, const SimParams& sim, const TakerParams& p = {})
      : mode_(mode), sim_(sim), p_(p) {}
  RobotCommand act(const ActorContext& ctx) override;
  std::string_view name() const override { return taker_mode_name(mode_); }

 private:
  RobotCommand drive_to_ball(const ActorContext& ctx, const Eigen::Vector2d& ball) const;
  RobotCommand clear_ball(const ActorContext& ctx, const Eigen::Vector2d& ball);

  TakerMode mode_;
  SimParams sim_;
  TakerParams p_;
  int side_ = -1;  // clear-ball: index of the field line the taker kicks toward
};

}  // namespace skillscope::sim
