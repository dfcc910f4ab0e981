// Ball retention on the dribbler: turning in place and driving a circle (paper eq. (5)).
#include <gtest/gtest.h>

#include "core/sim/ball_dynamics.h"
#include "core/sim/motion_controller.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {
using namespace testing;

// Turning in place at a steady omega, the ball (at R from the centre, moving sideways at
// omega R) needs omega^2 R toward the robot; the carpet gives mu g against the patch slip
// (omega R sideways plus the backspin's forward patch speed) and the bar bar_accel. The
// face's normal force is what is left, and the bar's grip on it must hold the sideways
// part of the carpet friction. Largest omega for which both hold, by bisection.
double predicted_turn_limit(const SimParams& p) {
  const DribblerParams& d = p.dribbler;
  const double R = contact(p);
  auto margin = [&](double w) {
    const double v = w * R;
    const double s = std::max(std::hypot(v, d.backspin_speed), d.slip_epsilon);
    const double normal = -w * w * R + d.mu * d.g * d.backspin_speed / s + d.bar_accel;
    return d.lateral_grip * normal - d.mu * d.g * v / s;
  };
  double lo = 0, hi = 30;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (margin(mid) > 0 ? lo : hi) = mid;
  }
  return lo;
}

// Spins a robot holding the ball up to omega and keeps it
// turning for two more seconds; true when the ball is still on the dribbler.
bool keeps_ball_turning(SimParams p, double omega) {
  p.robot.dribbling_omega_max = 50;
  p.robot.dribbling_alpha_max = 6;
  SimWorld w(p);
  w.add_robot(kBlue0, {0, 0}, 0);
  w.place_ball({contact(p), 0});
  RobotCommand c;
  c.dribbler = true;
  // Half the speed quickly, then the rest at 0.5 rad/s^2, so that the angular
  // acceleration's sideways need does not decide the outcome.
  const int steps = static_cast<int>((omega + 2.0) / p.physics_dt);
  for (int i = 0; i < steps; ++i) {
    c.max_omega = std::min(omega, 0.5 * omega + 0.5 * w.time());
    c.target_heading = w.robot(kBlue0)->heading + 3.1;  // always more to turn
    w.set_command(kBlue0, c);
    w.step();
  }
  return !w.ball_on_dribbler().empty();
}

// Largest omega on a 0.1 rad/s grid for which the simulated robot keeps the ball.
double simulated_turn_limit(const SimParams& p) {
  double best = 0;
  for (double w = 0.5; w < 6; w += 0.1) {
    if (!keeps_ball_turning(p, w)) break;
    best = w;
  }
  return best;
}

TEST(Dribbler, HoldsAStillBallAgainstTheFace) {
  SimWorld w;
  w.add_robot(kBlue0, {0, 0}, 0);
  w.place_ball({contact(w.params()) + 0.015, 0.01});
  RobotCommand c;
  c.dribbler = true;
  w.set_command(kBlue0, c);
  run_for(w, 1.0);
  ASSERT_EQ(w.ball_on_dribbler().size(), 1u);
  EXPECT_NEAR(w.ball().pos.x(), contact(w.params()), 2e-3);
  EXPECT_NEAR(w.ball().pos.y(), 0.0, 2e-3);
}

TEST(Dribbler, SlowTurnKeepsTheBallAndFastTurnLosesIt) {
  const SimParams p;
  const double limit = predicted_turn_limit(p);
  EXPECT_TRUE(keeps_ball_turning(p, 0.8 * limit));
  EXPECT_FALSE(keeps_ball_turning(p, 1.25 * limit));
}

TEST(Dribbler, TurnLimitMatchesTheForceBalanceAndRisesWithMu) {
  SimParams low, high;
  high.dribbler.mu = 2 * low.dribbler.mu;
  const double sim_low = simulated_turn_limit(low), sim_high = simulated_turn_limit(high);
  EXPECT_NEAR(sim_low, predicted_turn_limit(low), 0.12 * predicted_turn_limit(low));
  EXPECT_NEAR(sim_high, predicted_turn_limit(high), 0.12 * predicted_turn_limit(high));
  EXPECT_GT(sim_high, sim_low);
}

TEST(Dribbler, DrivingWithoutTheDribblerLeavesTheBallBehindOnATurn) {
  SimParams p;
  p.robot.dribbling_omega_max = 50;
  SimWorld w(p);
  w.add_robot(kBlue0, {0, 0}, 0);
  w.place_ball({contact(p), 0});
  RobotCommand c;
  c.target_heading = 3.0;
  c.dribbler = false;
  w.set_command(kBlue0, c);
  run_for(w, 1.0);
  EXPECT_TRUE(w.ball_on_dribbler().empty());
  EXPECT_GT((w.ball().pos - Eigen::Vector2d(contact(p), 0)).norm(), 0.0);
  EXPECT_LT(w.ball().pos.norm(), 0.5);
}

// Steady motion on a circle of radius rc at speed s, the heading turned inward by
// `offset`, with the ball resting on the contact point and moving with it.
DribblerForce circle_force(const SimParams& p, double s, double rc, double offset) {
  RobotKinematics k;
  k.pos = {rc, 0};  // centre at the origin, moving counter-clockwise
  k.vel = {0, s};
  k.accel = {-s * s / rc, 0};
  k.omega = s / rc;
  k.heading = kPi / 2 + offset;
  const Eigen::Vector2d h(std::cos(k.heading), std::sin(k.heading));
  const Eigen::Vector2d r = contact(p) * h;
  const Eigen::Vector2d ball = k.pos + r;
  const Eigen::Vector2d ball_vel = k.vel + k.omega * Eigen::Vector2d(-r.y(), r.x());
  return dribbler_force(k, ball, ball_vel, p);
}

// The paper's setting: no backspin and no bar pull, so the carpet only opposes motion.
SimParams paper_setting(double mu) {
  SimParams p;
  p.dribbler.backspin_speed = 0;
  p.dribbler.bar_accel = 0;
  p.dribbler.mu = mu;
  return p;
}

// Highest speed on the circle that the hold can take with the heading along the motion.
double no_offset_speed_limit(const SimParams& p, double rc) {
  double lo = 0.01, hi = 10;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (circle_force(p, mid, rc, 0.0).saturated ? hi : lo) = mid;
  }
  return lo;
}

TEST(DribblerForce, CircleNeedsTheHeadingOffsetOfEquation5AboveTheGripLimit) {
  const SimParams p = paper_setting(0.306);
  const double rc = 0.5, s = 1.4 * no_offset_speed_limit(p, rc);
  const double phi = std::atan(s * s / rc / (p.dribbler.mu * p.dribbler.g));  // eq. (5)
  EXPECT_TRUE(circle_force(p, s, rc, 0.0).saturated);
  EXPECT_FALSE(circle_force(p, s, rc, phi).saturated);
  EXPECT_TRUE(circle_force(p, s, rc, phi + 0.6).saturated);  // too far inward fails too
}

// Facing along the motion, the needed force leans from the face normal by eq. (5)'s phi;
// the grip holds while tan(phi) <= lateral_grip, so the limit is about
// sqrt(R mu g lateral_grip) (lower in fact: the ball runs 9.65 cm ahead of the centre, so
// its velocity, and the carpet's drag, lean from the heading) and scales with sqrt(mu).
TEST(DribblerForce, NoOffsetSpeedLimitFollowsEquation5AndScalesWithSqrtMu) {
  const double rc = 0.5;
  const SimParams low = paper_setting(0.306), high = paper_setting(0.612);
  const double predicted = std::sqrt(rc * 0.306 * 9.81 * low.dribbler.lateral_grip);
  EXPECT_LT(no_offset_speed_limit(low, rc), predicted);
  EXPECT_GT(no_offset_speed_limit(low, rc), 0.6 * predicted);
  EXPECT_NEAR(no_offset_speed_limit(high, rc) / no_offset_speed_limit(low, rc), std::sqrt(2.0),
              1e-3);
}

// In the Box2D world: a robot driving a circle of radius 0.5 m at 1 m/s with prescribed
// velocities, holding the ball, in the paper's setting (no backspin, no bar pull). The
// heading is kept at the tangent plus phi_scale times eq. (5)'s phi for the current speed.
bool sim_keeps_ball_on_circle(double phi_scale) {
  SimParams p = paper_setting(0.306);
  SimWorld w(p);
  const Eigen::Vector2d centre(0, 0.5);
  w.add_robot(kBlue0, {0, 0}, 0);
  w.place_ball({contact(p), 0});
  RobotCommand c;
  c.dribbler = true;
  for (int i = 0; i < 1000; ++i) {  // 5 s: 1.6 laps
    const auto r = *w.robot(kBlue0);
    const Eigen::Vector2d rel = r.pos - centre;
    const Eigen::Vector2d tangent = Eigen::Vector2d(-rel.y(), rel.x()).normalized();  // ccw
    const Eigen::Vector2d radial = -rel.normalized();
    const double speed = r.vel.norm();
    c.velocity = 1.0 * tangent + 2.0 * (rel.norm() - 0.5) * radial;  // stay on the circle
    const double phi = std::atan(speed * speed / 0.5 / (p.dribbler.mu * p.dribbler.g));
    const double heading = std::atan2(tangent.y(), tangent.x()) + phi_scale * phi;
    c.angular_velocity = speed / 0.5 + 10.0 * wrap_angle(heading - r.heading);
    w.set_command(kBlue0, c);
    w.step();
    if (w.ball_on_dribbler().empty()) return false;
  }
  return true;
}

TEST(Dribbler, CircleInTheSimulatorNeedsTheHeadingOffsetOfEquation5) {
  EXPECT_TRUE(sim_keeps_ball_on_circle(1.0));
  EXPECT_FALSE(sim_keeps_ball_on_circle(0.0));
  EXPECT_FALSE(sim_keeps_ball_on_circle(2.5));  // far too much inward fails too
}

TEST(DribblerForce, BackspinPullsAStillBallIntoTheFace) {
  SimParams p;
  RobotKinematics k;
  const DribblerForce f = dribbler_force(k, {contact(p) + 0.01, 0}, {0, 0}, p);
  EXPECT_LT(f.accel.x(), 0);
  EXPECT_NEAR(f.accel.y(), 0, 1e-12);
}

// Two robots face to face, slightly offset and turned (2 deg), both driving into the ball.
// Returns the ball's top speed over 2 s.
double pinched_ball_top_speed(bool dribblers) {
  const SimParams p;
  SimWorld w(p);
  const double c = contact(p);
  const double turn = 2.0 * kPi / 180;
  w.add_robot(kBlue0, {-c - 0.002, 0}, 0);
  w.add_robot(kYellow0, {c + 0.002, 0.01}, kPi + turn);
  w.place_ball({0, 0});
  RobotCommand a, b;
  a.target_pos = {-c + 0.05, 0};
  a.dribbler = dribblers;
  b.target_pos = {c - 0.05, 0.01};
  b.target_heading = kPi + turn;
  b.dribbler = dribblers;
  w.set_command(kBlue0, a);
  w.set_command(kYellow0, b);
  double top = 0;
  for (int i = 0; i < 400; ++i) {
    w.step();
    top = std::max(top, w.ball().vel.norm());
  }
  return top;
}

// The bars' sideways grip is bounded by the faces' real contact force, which is large when
// the robots push each other through the ball: the ball stays pinched (the paper's
// stalemate, which its 1 s steal rule ends). Without the bars' grip (dribblers off) the
// frictionless faces squeeze it out sideways.
TEST(Dribbler, BallPinchedBetweenTwoRunningDribblersStallsInsteadOfSquirtingOut) {
  EXPECT_LT(pinched_ball_top_speed(true), 0.25);
  EXPECT_GT(pinched_ball_top_speed(false), 0.4);
}

TEST(DribblerForce, PressedFaceRaisesTheSidewaysGrip) {
  const SimParams p;
  RobotKinematics k;                             // at rest, facing +x
  const Eigen::Vector2d ball(contact(p), 0.01);  // 1 cm off the bar's centre
  const DribblerForce free = dribbler_force(k, ball, {0, 0}, p);
  const DribblerForce pressed = dribbler_force(k, ball, {0, 0}, p, 40.0);
  EXPECT_GT(std::abs(pressed.accel.y()), 2 * std::abs(free.accel.y()));
}

}  // namespace
}  // namespace skillscope::sim
