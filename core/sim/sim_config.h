// The physics tunables of the simulator, in SI units, as plain values. Their defaults are
// those of proto/skillscope_sim.proto (docs/sim.md argues them); sim_config_io.h reads
// them from the project config.
#pragma once

#include <cstdint>

#include "skillscope_sim.pb.h"

namespace skillscope::sim {

// Two-phase ball deceleration (field notes; SSL_BallModelStraightTwoPhase).
struct BallParams {
  // Defaults: config::SimBallConfig (proto/skillscope_sim.proto), their single source.
  static const config::SimBallConfig& proto_defaults() {
    return config::SimBallConfig::default_instance();
  }
  double radius = proto_defaults().radius();  // m, SSL rules (43 mm diameter)
  double mass = proto_defaults().mass();      // kg, SSL rules
  // m/s^2 while sliding (TIGERs division A measurement)
  double acc_slide = proto_defaults().acc_slide();
  double acc_roll = proto_defaults().acc_roll();  // m/s^2 while rolling
  // rolling starts at k_switch * (speed after the last impulse)
  double k_switch = proto_defaults().k_switch();
  // A velocity change larger than this within one step that the model did not cause
  // (a bounce, a kick, a release) restarts the sliding phase.
  double impulse_threshold = proto_defaults().impulse_threshold();  // m/s
  double restitution_robot = proto_defaults().restitution_robot();  // ball against a robot's body
  double restitution_wall = proto_defaults().restitution_wall();  // ball against the boundary walls
};

// A robot: a disc with a flat front (dribbler and kicker on the face).
struct RobotParams {
  // Defaults: config::SimRobotConfig (proto/skillscope_sim.proto), their single source.
  static const config::SimRobotConfig& proto_defaults() {
    return config::SimRobotConfig::default_instance();
  }
  double radius = proto_defaults().radius();  // m, SSL rules: at most 180 mm diameter
  // m, centre to the flat face (teams: 71.5-80 mm)
  double face_distance = proto_defaults().face_distance();
  double mass = proto_defaults().mass();            // kg, typical SSL robot
  double v_max = proto_defaults().v_max();          // m/s
  double a_max = proto_defaults().a_max();          // m/s^2
  double omega_max = proto_defaults().omega_max();  // rad/s
  double alpha_max = proto_defaults().alpha_max();  // rad/s^2
  // Firmware limits while carrying the ball on the running dribbler (field notes: robots
  // drive slower while dribbling, ~1 m/s); commands may lower them further.
  double dribbling_v_max = proto_defaults().dribbling_v_max();          // m/s
  double dribbling_omega_max = proto_defaults().dribbling_omega_max();  // rad/s
  double dribbling_alpha_max = proto_defaults().dribbling_alpha_max();  // rad/s^2
  // robot against robot (bodies sliding past)
  double friction_robot = proto_defaults().friction_robot();
};

// Ball retention on the dribbler (docs/sim.md, "Dribbler"); paper eq. (5).
struct DribblerParams {
  // Defaults: config::SimDribblerConfig (proto/skillscope_sim.proto), their single source.
  static const config::SimDribblerConfig& proto_defaults() {
    return config::SimDribblerConfig::default_instance();
  }
  double width = proto_defaults().width();  // m, dribbler bar width (grSim, ER-Force)
  // Capture zone around the contact point (face + ball radius), in the robot frame.
  // m, ball centre closer to the face than the contact point
  double zone_behind = proto_defaults().zone_behind();
  double zone_ahead = proto_defaults().zone_ahead();  // m, ball centre beyond the contact point
  // Carpet friction coefficient mu of eq. (5): a dribbled ball slides on the carpet, and
  // the carpet pushes it with mu * g against the slip of its contact patch. Default:
  // |acc_slide| / g, since the free ball's sliding phase is the same kinetic friction.
  double mu = proto_defaults().mu();
  double g = proto_defaults().g();  // m/s^2
  // Backspin: the bar drives the ball's contact patch forward at this speed relative to
  // the ball centre, so the carpet pulls the ball toward the robot. 0 gives the paper's
  // eq. (5) setting, where the carpet only opposes the ball's motion.
  double backspin_speed = proto_defaults().backspin_speed();  // m/s
  // m/s^2, extra pull of the spinning bar on the ball
  double bar_accel = proto_defaults().bar_accel();
  // friction coefficient of the bar along its length
  double lateral_grip = proto_defaults().lateral_grip();
  // m/s, slip below which carpet friction fades (static)
  double slip_epsilon = proto_defaults().slip_epsilon();
  // ball off the front of a robot whose dribbler runs (damped)
  double restitution = proto_defaults().restitution();
  // m: the ball counts as on the face this close to it
  double touch_tolerance = proto_defaults().touch_tolerance();
  // Spring-damper that keeps the ball on the contact point sideways (natural frequency,
  // damping ratio), within the grip.
  double spring_omega = proto_defaults().spring_omega();  // rad/s
  double spring_zeta = proto_defaults().spring_zeta();
};

struct KickerParams {
  // Defaults: config::SimKickerConfig (proto/skillscope_sim.proto), their single source.
  static const config::SimKickerConfig& proto_defaults() {
    return config::SimKickerConfig::default_instance();
  }
  double max_speed = proto_defaults().max_speed();  // m/s, rules since 2018
  double width = proto_defaults().width();          // m, kicker plate width
  // m, ball centre beyond the contact point still kickable
  double zone_ahead = proto_defaults().zone_ahead();
  double recharge = proto_defaults().recharge();  // s between two kicks
};

struct SimParams {
  // Defaults: config::SimPhysicsConfig (proto/skillscope_sim.proto), their single source.
  static const config::SimPhysicsConfig& proto_defaults() {
    return config::SimPhysicsConfig::default_instance();
  }
  double physics_dt = proto_defaults().dt();  // s, fixed Box2D step
  int velocity_iterations = proto_defaults().velocity_iterations();
  int position_iterations = proto_defaults().position_iterations();
  BallParams ball;
  RobotParams robot;
  DribblerParams dribbler;
  KickerParams kicker;
};

}  // namespace skillscope::sim
