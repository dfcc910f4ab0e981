// The fusion against known trajectories seen through four noisy, overlapping cameras.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/common/angles.h"
#include "core/world/kalman_filters.h"
#include "tests/support/world_test_util.h"
#include "tests/support/temp_dir.h"

namespace skillscope::world {
namespace {

using testing::SyntheticScene;
using testing::TwoPhaseKick;
using testing::VisionSimOptions;

constexpr double kSigma = 0.003;

// The ball crosses the middle of the field (all four cameras' overlap) and rolls out.
TwoPhaseKick crossing_kick() {
  TwoPhaseKick k;
  k.t0 = 1.5;
  k.p0 = {-2.0, -0.8};
  k.v0 = Eigen::Vector2d(4.0, 1.6).normalized() * 4.0;
  // Not the filter's defaults (3.0, 0.3, 0.64): the model is only approximately known.
  k.acc_slide = 2.6;
  k.acc_roll = 0.36;
  k.k_switch = 0.6;
  return k;
}

struct Errors {
  double pos_rms = 0, vel_max = 0;
  int n = 0;
};

TEST(FusionAccuracy, RollingBallPositionRmsBelowSeventyPercentOfNoise) {
  const TwoPhaseKick kick = crossing_kick();
  SyntheticScene scene;
  scene.ball = [&](double t) { return std::optional(kick.at(t)); };
  VisionSimOptions o;
  o.seed = 7;
  o.duration = 7.0;
  o.noise_sigma = kSigma;
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::add_vision(b, scene, o);
  auto run = testing::run_world(b.write(dir.file("ball.log")));
  ASSERT_FALSE(run.frames.empty());

  const double roll_start = kick.t0 + kick.switch_time() + 0.3;  // settled after the switch
  double sum2 = 0, vel_max = 0;
  int n = 0;
  double vel_max_tracking = 0;
  for (const auto& f : run.frames) {
    if (f.t_capture < o.t_start + 0.1) continue;  // candidates need a few detections
    ASSERT_TRUE(f.ball.has_value()) << "frame " << f.index;
    const auto truth = kick.at(f.t_capture);
    if (f.t_capture > o.t_start + 0.1) {
      vel_max_tracking = std::max(vel_max_tracking, (f.ball->vel - truth.vel).norm());
    }
    if (f.t_capture < roll_start || truth.vel.norm() < 0.05) continue;
    sum2 += (f.ball->pos - truth.pos).squaredNorm() / 2;  // per axis
    vel_max = std::max(vel_max, (f.ball->vel - truth.vel).norm());
    ++n;
  }
  ASSERT_GT(n, 100);
  const double rms = std::sqrt(sum2 / n);
  std::printf(
      "rolling ball: per-axis position RMS %.2f mm (noise %.1f mm), max velocity error %.3f m/s\n",
      rms * 1000, kSigma * 1000, vel_max);
  EXPECT_LE(rms, 0.7 * kSigma);
  EXPECT_LE(vel_max, 0.15);
}

TEST(FusionAccuracy, BallVelocityWithinTolerance0p1SecondsAfterTrackingStartsAndAfterKick) {
  const TwoPhaseKick kick = crossing_kick();
  SyntheticScene scene;
  scene.ball = [&](double t) { return std::optional(kick.at(t)); };
  VisionSimOptions o;
  o.seed = 8;
  o.duration = 4.0;
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::add_vision(b, scene, o);
  auto run = testing::run_world(b.write(dir.file("ball.log")));
  double worst_start = 0, worst_kick = 0;
  for (const auto& f : run.frames) {
    if (f.t_capture < o.t_start + 0.1) continue;
    ASSERT_TRUE(f.ball.has_value());
    const double err = (f.ball->vel - kick.at(f.t_capture).vel).norm();
    if (f.t_capture >= o.t_start + 0.1 && f.t_capture < kick.t0)
      worst_start = std::max(worst_start, err);
    if (f.t_capture >= kick.t0 + 0.1) worst_kick = std::max(worst_kick, err);
  }
  std::printf("ball velocity: max error %.3f m/s after start, %.3f m/s from 0.1 s after the kick\n",
              worst_start, worst_kick);
  EXPECT_LE(worst_start, 0.15);
  // After a kick the deceleration must be learnt again (it is not assumed): a bit more.
  EXPECT_LE(worst_kick, 0.2);
}

SyntheticScene circling_robots() {
  SyntheticScene s;
  // Circles through the cameras' overlap around the centre, both directions, so headings
  // wrap through +-pi many times.
  s.robots.push_back([](double t) {
    return testing::circle_robot(TeamColor::kYellow, 3, {0.0, 0.0}, 1.0, 1.5, 0.0, 0.0, t);
  });
  s.robots.push_back([](double t) {
    return testing::circle_robot(TeamColor::kBlue, 5, {0.3, -0.2}, 0.6, -2.5, 1.0, 0.7, t);
  });
  return s;
}

TEST(FusionAccuracy, RobotsOnCurvesKeepPositionHeadingAndVelocity) {
  const SyntheticScene scene = circling_robots();
  VisionSimOptions o;
  o.seed = 9;
  o.duration = 6.0;
  o.heading_sigma = 0.035;   // 2 deg
  o.camera_phase_s = 0.003;  // unsynchronised cameras
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::add_vision(b, scene, o);
  auto run = testing::run_world(b.write(dir.file("robots.log")));
  ASSERT_FALSE(run.frames.empty());
  double pos2 = 0, head2 = 0, vel_max = 0, omega_max = 0;
  int n = 0;
  for (const auto& f : run.frames) {
    if (f.t_capture < o.t_start + 0.3) continue;
    ASSERT_EQ(f.robots.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto truth = scene.robots[i](f.t_capture);
      const auto r = f.robot(truth.team, truth.id);
      ASSERT_TRUE(r.has_value());
      pos2 += ((*r)->pos - truth.pos).squaredNorm() / 2;
      head2 += std::pow(wrap_angle((*r)->heading - truth.heading), 2);
      vel_max = std::max(vel_max, ((*r)->vel - truth.vel).norm());
      omega_max = std::max(omega_max, std::abs((*r)->omega - truth.omega));
      EXPECT_GT((*r)->heading, -kPi);
      EXPECT_LE((*r)->heading, kPi);
      ++n;
    }
  }
  const double pos_rms = std::sqrt(pos2 / n), head_rms = std::sqrt(head2 / n);
  std::printf(
      "robots on curves: position RMS %.2f mm, heading RMS %.2f deg, max velocity error %.3f m/s, "
      "max omega error %.2f rad/s\n",
      pos_rms * 1000, head_rms * 180 / kPi, vel_max, omega_max);
  EXPECT_LE(pos_rms, kSigma);
  EXPECT_LE(head_rms, 0.02);  // noise is 0.035 rad
  EXPECT_LE(vel_max, 0.3);
  EXPECT_LE(omega_max, 1.0);
}

struct Steps {
  double robot = 0, ball = 0;
};

// Largest frame-to-frame change of the estimate beyond the true motion, for a robot on a
// circle and a ball rolling through every camera border.
Steps handover_steps(const VisionSimOptions& o) {
  SyntheticScene scene = circling_robots();
  scene.robots.resize(1);
  TwoPhaseKick kick = crossing_kick();
  kick.t0 = o.t_start + 0.5;
  scene.ball = [&](double t) { return std::optional(kick.at(t)); };
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::add_vision(b, scene, o);
  auto run = testing::run_world(b.write(dir.file("handover.log")));
  EXPECT_GT(run.frames.size(), 100u);
  Steps worst;
  for (std::size_t i = 1; i < run.frames.size(); ++i) {
    const auto& a = run.frames[i - 1];
    const auto& c = run.frames[i];
    if (a.t_capture < o.t_start + 0.3) continue;
    if (std::abs(a.t_capture - kick.t0) < 0.3) continue;  // the kick itself is a jump
    const auto ra = a.robot(TeamColor::kYellow, 3), rc = c.robot(TeamColor::kYellow, 3);
    EXPECT_TRUE(ra && rc && a.ball && c.ball);
    if (!(ra && rc && a.ball && c.ball)) break;
    const auto ta = scene.robots[0](a.t_capture), tc = scene.robots[0](c.t_capture);
    worst.robot = std::max(worst.robot, (((*rc)->pos - (*ra)->pos) - (tc.pos - ta.pos)).norm());
    const auto ba = kick.at(a.t_capture), bc = kick.at(c.t_capture);
    worst.ball = std::max(worst.ball, ((c.ball->pos - a.ball->pos) - (bc.pos - ba.pos)).norm());
  }
  return worst;
}

TEST(FusionAccuracy, NoJumpAtCameraHandoverDespiteCalibrationOffsets) {
  // Noise-free detections, each camera 4 mm off in its own direction: entering or leaving
  // an overlap shifts the measurement mean by ~2.8 mm (half the 5.7 mm between two
  // cameras). A tracker that follows one camera would jump 5.7 mm; ours must stay below
  // the offset and must not overshoot.
  VisionSimOptions o;
  o.seed = 10;
  o.duration = 5.0;
  o.camera_phase_s = 0.002;
  o.noise_sigma = 0;
  o.heading_sigma = 0;
  o.camera_bias = 0.004;
  const Steps s = handover_steps(o);
  std::printf(
      "handover, 4 mm calibration offsets, no noise: largest step beyond true motion: "
      "robot %.2f mm, ball %.2f mm\n",
      s.robot * 1000, s.ball * 1000);
  EXPECT_LE(s.robot, o.camera_bias);
  EXPECT_LE(s.ball, o.camera_bias);
}

TEST(FusionAccuracy, NoisyHandoverStepsStayWithinNoiseLevel) {
  VisionSimOptions o;
  o.seed = 11;
  o.duration = 5.0;
  o.camera_phase_s = 0.002;
  const Steps s = handover_steps(o);
  std::printf(
      "handover, 3 mm noise: largest step beyond true motion: robot %.2f mm, ball %.2f mm\n",
      s.robot * 1000, s.ball * 1000);
  // A duplicated or restarted track would jump by centimetres.
  EXPECT_LE(s.robot, 3 * kSigma);
  EXPECT_LE(s.ball, 3 * kSigma);
}

}  // namespace
}  // namespace skillscope::world
