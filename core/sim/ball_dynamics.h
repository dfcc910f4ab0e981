// Ball forces that Box2D does not model: two-phase carpet deceleration, the dribbler's
// hold (paper eq. (5)) and the kicker. Pure functions in SI units, independent of Box2D.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/sim/sim_config.h"

namespace skillscope::sim {

// Sliding or rolling, and the speed at which sliding turns into rolling.
struct BallPhase {
  bool sliding = false;
  double v_switch = 0;  // m/s
  // Starts a sliding phase after an impulse that left the ball at `speed`.
  void restart(double speed, const BallParams& p) {
    sliding = true;
    v_switch = p.k_switch * speed;
  }
};

// Speed after `dt` of free motion from `speed`, switching phase inside the step when
// needed; updates `phase`. Never negative.
double decelerate(double speed, double dt, BallPhase& phase, const BallParams& p);

// The kinematics of one robot as the dribbler sees it (world frame, SI).
struct RobotKinematics {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  double heading = 0;
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();  // velocity for the coming step
  double omega = 0;
  Eigen::Vector2d accel = Eigen::Vector2d::Zero();  // over the coming step
  double alpha = 0;
};

// Distance from the robot centre to the ball centre when the ball touches the face.
inline double contact_distance(const RobotParams& r, const BallParams& b) {
  return r.face_distance + b.radius;
}

// Ball position in the robot frame (x forward along the heading, y to the left).
Eigen::Vector2d to_robot_frame(const RobotKinematics& k, const Eigen::Vector2d& p);

// True when the ball centre lies in the dribbler's capture zone.
bool in_dribbler_zone(const RobotKinematics& k, const Eigen::Vector2d& ball, const SimParams& p);
bool on_kicker(const RobotKinematics& k, const Eigen::Vector2d& ball, const SimParams& p);

struct DribblerForce {
  Eigen::Vector2d accel = Eigen::Vector2d::Zero();   // applied to the ball, world frame
  Eigen::Vector2d needed = Eigen::Vector2d::Zero();  // what holding it exactly would need
  bool saturated = false;  // the needed force left the friction/backspin region
};

// Acceleration of a ball in the dribbler's zone (docs/sim.md, "Dribbler"), besides the
// face's normal force, which is Box2D's contact. Per unit mass: the carpet's kinetic
// friction mu g against the slip of the ball's contact patch (ball velocity plus the
// backspin's forward patch speed), the bar's pull bar_accel toward the robot, and the
// bar's sideways grip |G| <= lateral_grip N, where N is the normal force the face must
// give for the ball to follow the contact point (whose acceleration is the robot's plus
// alpha x r minus omega^2 r). G is what a spring-damper asks to keep the ball on the
// contact point. The ball leaves the face when the pull cannot supply the centripetal
// need, and slides along the bar when the grip cannot; with no backspin, driving a circle
// needs G = 0 exactly when the heading is turned inward by phi = atan(omega^2 R / (mu g)),
// the paper's eq. (5).
// `pressed` is the face's normal force per unit ball mass that Box2D's contact actually
// gave in the last step (m/s^2): when something presses the ball into the face (another
// robot's face in a stalemate), the grip is bounded by that force, not only by what
// following the contact point needs (Coulomb friction scales with the real normal force).
DribblerForce dribbler_force(const RobotKinematics& k, const Eigen::Vector2d& ball_pos,
                             const Eigen::Vector2d& ball_vel, const SimParams& p,
                             double pressed = 0);

// Ball velocity right after a kick at `speed` (capped at the rules' maximum) along the
// heading; the robot's sideways velocity is kept.
Eigen::Vector2d kick_velocity(const RobotKinematics& k, double speed, const KickerParams& p);

}  // namespace skillscope::sim
