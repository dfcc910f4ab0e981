// The fixed-lag ball smoother: what it gains over the causal filter, where it must not
// carry information (steps set by hand), and how the builder holds frames back for it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/world/ball_smoother.h"
#include "core/world/kalman_filters.h"
#include "tests/support/synthetic_vision.h"
#include "tests/support/temp_dir.h"
#include "tests/support/world_test_util.h"

namespace skillscope::world {
namespace {

constexpr double kSigma = 0.003, kJerk = 1.0, kTau = 1.0;

// A ball rolling at constant velocity, measured every 1/120 s with kSigma noise: filtered
// and smoothed (with every later measurement) position errors per axis, squared and summed.
struct RollingErrors {
  double filtered2 = 0, smoothed2 = 0;
  int n = 0;
};

RollingErrors rolling_run(int steps) {
  testing::Rng rng(11);
  const Eigen::Vector2d v(1.2, -0.7);
  PlanarAccelFilter kf;
  BallSmoother smoother;
  std::vector<Eigen::Vector2d> filtered;
  const double dt = 1.0 / 120;
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    const Eigen::Vector2d z = v * t + kSigma * Eigen::Vector2d(rng.gaussian(), rng.gaussian());
    if (i == 0) {
      kf.reset(t, z, kSigma, 4.0, 1.5);
      smoother.record(t, kf, kf, false, kTau);
    } else {
      kf.predict(t, kJerk, kTau);
      const PlanarAccelFilter predicted = kf;
      kf.update(z, kSigma);
      smoother.record(t, predicted, kf, true, kTau);
    }
    filtered.push_back(kf.pos());
  }
  RollingErrors r;
  for (int i = 60; i < steps - 60; ++i) {  // settled, and with future on the smoothed side
    const double t = i * dt;
    Eigen::Vector2d p, vel;
    EXPECT_TRUE(smoother.smoothed(t, kTau, p, vel));
    r.filtered2 += (filtered[i] - v * t).squaredNorm() / 2;
    r.smoothed2 += (p - v * t).squaredNorm() / 2;
    ++r.n;
  }
  return r;
}

TEST(BallSmoother, HalvesThePositionErrorOfTheCausalFilterOnARollingBall) {
  const RollingErrors r = rolling_run(600);
  const double filtered = std::sqrt(r.filtered2 / r.n), smoothed = std::sqrt(r.smoothed2 / r.n);
  std::printf("rolling ball at 120 Hz: filtered RMS %.2f mm, smoothed %.2f mm (noise %.1f mm)\n",
              filtered * 1000, smoothed * 1000, kSigma * 1000);
  EXPECT_LT(smoothed, 0.75 * filtered);
  EXPECT_LT(smoothed, 0.35 * kSigma);
}

TEST(BallSmoother, CarriesNothingBackAcrossAStepSetByHand) {
  PlanarAccelFilter kf;
  BallSmoother smoother;
  kf.reset(0, {0, 0}, kSigma, 4.0, 1.5);
  smoother.record(0, kf, kf, false, kTau);
  for (int i = 1; i <= 10; ++i) {  // still at the origin
    const double t = i * 0.01;
    kf.predict(t, kJerk, kTau);
    const PlanarAccelFilter predicted = kf;
    kf.update({0, 0}, kSigma);
    smoother.record(t, predicted, kf, true, kTau);
  }
  Eigen::Vector2d before_p, before_v;
  ASSERT_TRUE(smoother.smoothed(0.1, kTau, before_p, before_v));
  // Kicked: the state is set by hand, then the ball flies off at 4 m/s.
  kf.set_velocity({4, 0});
  smoother.record(0.1, kf, kf, false, kTau);
  for (int i = 11; i <= 20; ++i) {
    const double t = i * 0.01;
    kf.predict(t, kJerk, kTau);
    const PlanarAccelFilter predicted = kf;
    kf.update({4 * (t - 0.1), 0}, kSigma);
    smoother.record(t, predicted, kf, true, kTau);
  }
  Eigen::Vector2d p, v;
  ASSERT_TRUE(smoother.smoothed(0.05, kTau, p, v));
  EXPECT_NEAR(p.x(), 0, 1e-9);
  EXPECT_NEAR(v.x(), 0, 1e-6);
  // The kicked stretch itself is smoothed (its velocity is known from both sides).
  ASSERT_TRUE(smoother.smoothed(0.15, kTau, p, v));
  EXPECT_NEAR(v.x(), 4, 0.05);
}

TEST(BallSmoother, ForgetsOldStepsButKeepsTheLastBeforeTheCut) {
  PlanarAccelFilter kf;
  BallSmoother smoother;
  kf.reset(0, {0, 0}, kSigma, 4.0, 1.5);
  smoother.record(0, kf, kf, false, kTau);
  for (int i = 1; i <= 10; ++i) {
    kf.predict(i * 0.01, kJerk, kTau);
    smoother.record(i * 0.01, kf, kf, true, kTau);
  }
  smoother.forget_before(0.055);
  Eigen::Vector2d p, v;
  EXPECT_FALSE(smoother.smoothed(0.04, kTau, p, v));
  EXPECT_TRUE(smoother.smoothed(0.055, kTau, p, v));
  EXPECT_TRUE(smoother.smoothed(0.2, kTau, p, v));
}

// The builder with a lag: the same frames (indices, times, robots) as the causal run, in
// order, the last ones at the end of the log; only the ball differs, and it is closer.
TEST(BallSmoother, BuilderReleasesEveryFrameInOrderWithASmootherBallThanTheCausalFilter) {
  testing::TwoPhaseKick kick;
  kick.t0 = 1.5;
  kick.p0 = {-2.0, -0.8};
  kick.v0 = Eigen::Vector2d(4.0, 1.6).normalized() * 4.0;
  testing::SyntheticScene scene;
  scene.ball = [&](double t) { return std::optional(kick.at(t)); };
  testing::VisionSimOptions o;
  o.seed = 3;
  o.duration = 6.0;
  o.noise_sigma = kSigma;
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::add_vision(b, scene, o);
  const std::string log = b.write(dir.file("ball.log"));
  WorldOptions causal, smoothed;
  causal.fusion.ball_smoothing_lag_s = 0;
  smoothed.fusion.ball_smoothing_lag_s = 0.1;
  const auto a = testing::run_world(log, causal);
  const auto s = testing::run_world(log, smoothed);
  ASSERT_EQ(a.frames.size(), s.frames.size());
  ASSERT_GT(a.frames.size(), 300u);
  double causal2 = 0, smoothed2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    ASSERT_EQ(a.frames[i].index, s.frames[i].index);
    ASSERT_EQ(a.frames[i].t_capture, s.frames[i].t_capture);
    ASSERT_EQ(a.frames[i].robots.size(), s.frames[i].robots.size());
    ASSERT_EQ(a.frames[i].ball.has_value(), s.frames[i].ball.has_value());
    if (!a.frames[i].ball || a.frames[i].t_capture < o.t_start + 0.2) continue;
    const auto truth = kick.at(a.frames[i].t_capture);
    causal2 += (a.frames[i].ball->pos - truth.pos).squaredNorm() / 2;
    smoothed2 += (s.frames[i].ball->pos - truth.pos).squaredNorm() / 2;
    ++n;
  }
  ASSERT_GT(n, 200);
  const double rc = std::sqrt(causal2 / n), rs = std::sqrt(smoothed2 / n);
  std::printf("kick through four cameras: causal RMS %.2f mm, smoothed (0.1 s) %.2f mm\n",
              rc * 1000, rs * 1000);
  EXPECT_LT(rs, 0.8 * rc);
  EXPECT_LT(rs, 0.5 * kSigma);
}

}  // namespace
}  // namespace skillscope::world
