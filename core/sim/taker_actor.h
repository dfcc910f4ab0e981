// The taker T of the paper's passing-with-marking domain (section 4.2): drive-to-ball heads
// for the ball and tries to take it; clear-ball waits facing the ball beside the robot
// that shields it and kicks it away as soon as that robot's turn exposes it.
#pragma once

#include <Eigen/Core>
#include <span>

#include "core/sim/actor.h"
#include "core/sim/ball_approach.h"
#include "core/sim/sim_config.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

enum class TakerMode { kDriveToBall, kClearBall };
const char* taker_mode_name(TakerMode m);

struct TakerParams {
  // Defaults: config::TakerConfig (proto/skillscope_sim.proto), their single source.
  static const config::TakerConfig& proto_defaults() {
    return config::TakerConfig::default_instance();
  }
  // m, centre-to-ball distance below which the dribbler runs
  double dribbler_range = proto_defaults().dribbler_range();
  // m/s, the rules' maximum: the ball should leave the field
  double clear_kick_speed = proto_defaults().clear_kick_speed();
  // m, centre to ball while clear-ball waits for the ball to be exposed
  double clear_press_distance = proto_defaults().clear_press_distance();
  // m, centre to ball within which clear-ball strikes an exposed ball
  double clear_reach = proto_defaults().clear_reach();
  // rad: a kick meeting a robot's body nearer its normal than this does not clear the ball
  double clear_glance = proto_defaults().clear_glance_rad();
  // clear-ball: judge and strike the ball where it will be when T reaches it
  bool clear_lead_ball = proto_defaults().clear_lead_ball();
  // m: clear-ball strikes even if its body must shove another robot this much aside
  double clear_shove = proto_defaults().clear_shove();
  // drive-to-ball: round, not through, a robot on the way to the ball
  bool drive_around_robots = proto_defaults().drive_around_robots();
  ApproachParams approach;
};

// How the ball looks to a clear-ball taker at `self`: can its face reach the ball on the
// straight line it stands on, and would a kick along that line clear the ball?
struct ClearView {
  Eigen::Vector2d dir = Eigen::Vector2d(1, 0);       // unit, self to the ball: the kick
  Eigen::Vector2d strike = Eigen::Vector2d::Zero();  // self's centre with its face on the ball
  // The straight drive to `strike` keeps two robot radii from every other robot: the
  // ball is not behind another robot's body.
  bool reachable = false;
  // The ball kicked along `dir` meets no robot's body (robots as discs) closer than
  // `glance` to the body's normal: it is not driven into a robot, a ball on a dribbler
  // included.
  bool clears = false;
  bool exposed() const { return reachable && clears; }
};
ClearView clear_view(const Eigen::Vector2d& self, const Eigen::Vector2d& ball,
                     std::span<const Eigen::Vector2d> others, const SimParams& sim, double glance,
                     double shove = 0);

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
  bool striking_ = false;  // clear-ball: driving through an exposed ball
};

}  // namespace skillscope::sim
