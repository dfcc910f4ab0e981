// Every tunable of the simulator, in SI units, with documented defaults (docs/sim.md).
#pragma once

#include <cstdint>

namespace skillscope::sim {

// Two-phase ball deceleration (field notes; SSL_BallModelStraightTwoPhase).
struct BallParams {
  double radius = 0.0215;     // m, SSL rules (43 mm diameter)
  double mass = 0.046;        // kg, SSL rules
  double acc_slide = -3.0;    // m/s^2 while sliding (TIGERs division A measurement)
  double acc_roll = -0.26;    // m/s^2 while rolling
  double k_switch = 0.64;     // rolling starts at k_switch * (speed after the last impulse)
  // A velocity change larger than this within one step that the model did not cause
  // (a bounce, a kick, a release) restarts the sliding phase.
  double impulse_threshold = 0.05;  // m/s
  double restitution_robot = 0.3;   // ball against a robot's body
  double restitution_wall = 0.55;   // ball against the boundary walls
};

// A robot: a disc with a flat front (dribbler and kicker on the face).
struct RobotParams {
  double radius = 0.09;         // m, SSL rules: at most 180 mm diameter
  double face_distance = 0.075; // m, centre to the flat face (teams: 71.5-80 mm)
  double mass = 2.5;            // kg, typical SSL robot
  double v_max = 3.0;           // m/s
  double a_max = 3.0;           // m/s^2
  double omega_max = 10.0;      // rad/s
  double alpha_max = 40.0;      // rad/s^2
  // Firmware limits while carrying the ball on the running dribbler (field notes: robots
  // drive slower while dribbling, ~1 m/s); commands may lower them further.
  double dribbling_v_max = 1.5;      // m/s
  double dribbling_omega_max = 4.0;  // rad/s
  double dribbling_alpha_max = 15.0; // rad/s^2
  double friction_robot = 0.1;       // robot against robot (bodies sliding past)
};

// Ball retention on the dribbler (docs/sim.md, "Dribbler"); paper eq. 5.
struct DribblerParams {
  double width = 0.08;        // m, dribbler bar width (grSim, ER-Force)
  // Capture zone around the contact point (face + ball radius), in the robot frame.
  double zone_behind = 0.01;  // m, ball centre closer to the face than the contact point
  double zone_ahead = 0.02;   // m, ball centre beyond the contact point
  // Carpet friction coefficient mu of eq. 5: a dribbled ball slides on the carpet, and
  // the carpet pushes it with mu * g against the slip of its contact patch. Default:
  // |acc_slide| / g, since the free ball's sliding phase is the same kinetic friction.
  double mu = 0.306;
  double g = 9.81;            // m/s^2
  // Backspin: the bar drives the ball's contact patch forward at this speed relative to
  // the ball centre, so the carpet pulls the ball toward the robot. 0 gives the paper's
  // eq. 5 setting, where the carpet only opposes the ball's motion.
  double backspin_speed = 2.0;   // m/s
  double bar_accel = 1.0;     // m/s^2, extra pull of the spinning bar on the ball
  double lateral_grip = 0.5;  // friction coefficient of the bar along its length
  double slip_epsilon = 0.05; // m/s, slip below which carpet friction fades (static)
  double restitution = 0.05;  // ball off the front of a robot whose dribbler runs (damped)
  double touch_tolerance = 0.002;  // m: the ball counts as on the face this close to it
  // Spring-damper that keeps the ball on the contact point sideways (natural frequency,
  // damping ratio), within the grip.
  double spring_omega = 60.0; // rad/s
  double spring_zeta = 1.0;
};

struct KickerParams {
  double max_speed = 6.5;     // m/s, rules since 2018
  double width = 0.08;        // m, kicker plate width
  double zone_ahead = 0.015;  // m, ball centre beyond the contact point still kickable
  double recharge = 0.2;      // s between two kicks
};

struct SimParams {
  double physics_dt = 1.0 / 200.0;  // s, fixed Box2D step
  int velocity_iterations = 8;
  int position_iterations = 3;
  BallParams ball;
  RobotParams robot;
  DribblerParams dribbler;
  KickerParams kicker;
};

}  // namespace skillscope::sim
