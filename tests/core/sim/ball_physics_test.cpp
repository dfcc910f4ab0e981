// The free ball in the Box2D world against the two-phase model, the kicker and the walls.
#include <gtest/gtest.h>

#include "core/motion/ball_model.h"
#include "core/sim/ball_dynamics.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {
using namespace testing;

TEST(BallDecelerate, SwitchesFromSlidingToRollingAtKTimesKickSpeed) {
  BallParams p;
  BallPhase phase;
  phase.restart(4.0, p);
  double v = 4.0;
  const motion::BallModel model{p.acc_slide, p.acc_roll, p.k_switch};
  for (int i = 1; i <= 400; ++i) {
    v = decelerate(v, 0.01, phase, p);
    EXPECT_NEAR(v, model.speed(4.0, i * 0.01), 1e-9) << "t=" << i * 0.01;
  }
  EXPECT_FALSE(phase.sliding);
}

TEST(SimBall, FreeBallFollowsTheTwoPhaseModel) {
  SimWorld w;
  const double v0 = 4.0;
  w.place_ball({-4.5, 0.0}, {v0, 0.0});
  const motion::BallModel model{w.params().ball.acc_slide, w.params().ball.acc_roll,
                                w.params().ball.k_switch};
  for (double t : {0.25, 0.5, 1.0, 2.0, 2.5}) {
    while (w.time() < t - 1e-9) w.step();
    EXPECT_NEAR(w.ball().pos.x() + 4.5, model.distance(v0, t), 2e-3) << "t=" << t;
    EXPECT_NEAR(w.ball().vel.x(), model.speed(v0, t), 1e-3) << "t=" << t;
  }
  EXPECT_NEAR(w.ball().pos.y(), 0.0, 1e-6);
}

TEST(SimBall, BallComesToRestAtTheModelsDistance) {
  SimWorld w;
  w.place_ball({-4.0, 1.0}, {0.0, -1.5});
  run_for(w, 8.0);
  const motion::BallModel model{w.params().ball.acc_slide, w.params().ball.acc_roll,
                                w.params().ball.k_switch};
  EXPECT_NEAR(1.0 - w.ball().pos.y(), model.distance_to_rest(1.5), 3e-3);
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
}

TEST(SimBall, WallsStopTheBallAtTheBoundary) {
  SimWorld w;
  const double wall = w.field().width / 2 + w.field().boundary_width;
  w.place_ball({0.0, 2.5}, {0.0, 6.0});
  double max_y = 0;
  bool bounced = false;
  for (int i = 0; i < 600; ++i) {
    w.step();
    max_y = std::max(max_y, w.ball().pos.y());
    bounced = bounced || w.ball().vel.y() < 0;
  }
  EXPECT_TRUE(bounced);
  EXPECT_LE(max_y, wall - w.params().ball.radius + 2e-3);
  EXPECT_GT(max_y, wall - w.params().ball.radius - 5e-3);
}

class KickTest : public ::testing::Test {
 protected:
  // A robot at rest on the origin facing +x with the ball on its face.
  void SetUp() override {
    w.add_robot(kBlue0, {0, 0}, 0);
    w.place_ball({contact(w.params()) + 0.002, 0});
  }
  double speed_after_kick(double commanded) {
    RobotCommand c;
    c.kick_speed = commanded;
    w.set_command(kBlue0, c);
    for (int i = 0; i < 4; ++i) w.step();
    return w.ball().vel.norm();
  }
  SimWorld w;
};

TEST_F(KickTest, KickReachesTheCommandedSpeedAlongTheHeading) {
  const double v = speed_after_kick(4.0);
  EXPECT_NEAR(v, 4.0 - 4 * w.params().physics_dt * 3.0, 0.02);
  EXPECT_NEAR(w.ball().vel.y(), 0.0, 1e-3);
  const auto events = w.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().kind, BallEventKind::kKick);
}

TEST_F(KickTest, KickIsCappedAtTheRulesMaximum) {
  EXPECT_LE(speed_after_kick(12.0), w.params().kicker.max_speed + 1e-3);
  EXPECT_GT(w.ball().vel.norm(), 6.3);
}

TEST_F(KickTest, NoKickWhenTheBallIsNotOnTheFace) {
  w.place_ball({0.3, 0.0});
  EXPECT_LT(speed_after_kick(4.0), 1e-6);
}

}  // namespace
}  // namespace skillscope::sim
