// The judging rules the experiment and the rollouts share (judging.h), and the rollout
// judge's endings: completed, lost (cleared, stolen), out, kept and timed out.
#include "core/sim/judging.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/common/angles.h"
#include "core/sim/random.h"
#include "core/sim/rollout/rollout_judge.h"

namespace skillscope::sim {
namespace {

constexpr RobotId kBlue0{world::TeamColor::kBlue, 0};
constexpr RobotId kBlue1{world::TeamColor::kBlue, 1};
constexpr RobotId kYellow0{world::TeamColor::kYellow, 0};

world::RobotState facing(double x, double y, double heading) {
  world::RobotState r;
  r.pos = {x, y};
  r.heading = heading;
  return r;
}

TEST(Judging, AReceiverTakesABallWithinTheReceiveBearingOfItsHeadingOnly) {
  JudgeParams p;
  const auto r = facing(0, 0, 0);
  EXPECT_TRUE(receives(r, {0.1, 0}, p));
  const double in = p.receive_bearing - 0.01, out = p.receive_bearing + 0.01;
  EXPECT_TRUE(receives(r, {0.1 * std::cos(in), 0.1 * std::sin(in)}, p));
  EXPECT_TRUE(receives(r, {0.1 * std::cos(-in), 0.1 * std::sin(-in)}, p));
  EXPECT_FALSE(receives(r, {0.1 * std::cos(out), 0.1 * std::sin(out)}, p));
  EXPECT_FALSE(receives(r, {-0.1, 0}, p));
  // The heading wraps: facing -pi + 0.1, a ball straight behind the +x axis is ahead.
  EXPECT_TRUE(receives(facing(0, 0, -kPi + 0.1), {-0.1, 0}, p));
}

TEST(Judging, TheBallIsOutOnceItsCentreIsBeyondALineByMoreThanItsRadius) {
  world::FieldGeometry f;  // 9 x 6 m
  const double r = 0.0215;
  EXPECT_FALSE(ball_out_of_field({f.length / 2 + r - 1e-6, 0}, f, r));
  EXPECT_TRUE(ball_out_of_field({f.length / 2 + r + 1e-6, 0}, f, r));
  EXPECT_TRUE(ball_out_of_field({0, -(f.width / 2 + r + 1e-6)}, f, r));
  EXPECT_FALSE(ball_out_of_field({-f.length / 2, f.width / 2}, f, r));
}

TEST(StealTimer, StealsAfterStealTimeWithinReachAndABreakStartsAgain) {
  JudgeParams p;
  p.steal_time = 1.0;
  SimParams sim;
  StealTimer t(p, sim);
  const double reach = sim.robot.radius + sim.ball.radius + p.steal_tolerance;
  EXPECT_FALSE(t.update(0.0, reach));
  EXPECT_EQ(t.start(), 0.0);
  EXPECT_FALSE(t.update(0.5, reach - 0.01));
  EXPECT_FALSE(t.update(0.6, reach + 0.001));  // a break
  EXPECT_FALSE(t.start().has_value());
  EXPECT_FALSE(t.update(0.7, reach));
  EXPECT_FALSE(t.update(1.69, reach));
  EXPECT_TRUE(t.update(1.7, reach));
  EXPECT_FALSE(t.update(1.8, std::nullopt));  // no opponent
}

// A rollout judge for blue on a world with blue 0 (the kicker), blue 1 and yellow 0.
class RolloutJudgeEnds : public ::testing::Test {
 protected:
  void SetUp() override {
    params_.horizon = 2.0;
    world_.add_robot(kBlue0, {-1, 0}, 0);
    world_.add_robot(kBlue1, {1, 0}, kPi);  // faces blue 0
    world_.add_robot(kYellow0, {0, 2}, 0);
    world_.place_ball({0.85, 0});  // in front of blue 1
  }
  static BallEvent event(BallEventKind kind, RobotId who, double t = 0) {
    BallEvent e;
    e.kind = kind;
    e.robot = who;
    e.time = t;
    return e;
  }
  // Steps `w` and judges every step until the judge ends the rollout (it must by the
  // horizon; the loop stops a second after it regardless).
  std::optional<world::RolloutEnd> judge_until_end(SimWorld& w) const {
    RolloutJudge judge(params_, world::TeamColor::kBlue);
    std::optional<world::RolloutEnd> end;
    while (!end && w.time() < params_.horizon + 1.0) {
      w.step();
      end = judge.update(w, w.take_events());
    }
    return end;
  }
  RolloutParams params_;
  SimWorld world_{params_.sim, world::FieldGeometry{}};
};

TEST_F(RolloutJudgeEnds, APassReceivedInFrontByATeammateIsCompleted) {
  RolloutJudge judge(params_, world::TeamColor::kBlue);
  EXPECT_FALSE(judge.update(world_, {event(BallEventKind::kKick, kBlue0)}).has_value());
  EXPECT_TRUE(judge.in_flight_from(kBlue0));
  EXPECT_EQ(judge.update(world_, {event(BallEventKind::kTouch, kBlue1, 0.5)}),
            world::RolloutEnd::kCompleted);
  EXPECT_EQ(judge.kicks(), 1);
}

TEST_F(RolloutJudgeEnds, APassDeflectedOffATeammatesBackIsNotCompleted) {
  world_.place_ball({1.15, 0});  // behind blue 1
  RolloutJudge judge(params_, world::TeamColor::kBlue);
  judge.update(world_, {event(BallEventKind::kKick, kBlue0)});
  EXPECT_FALSE(judge.update(world_, {event(BallEventKind::kTouch, kBlue1, 0.5)}).has_value());
  EXPECT_FALSE(judge.in_flight_from(kBlue0));
}

TEST_F(RolloutJudgeEnds, AnOpponentsKickIsLost) {
  RolloutJudge judge(params_, world::TeamColor::kBlue);
  EXPECT_EQ(judge.update(world_, {event(BallEventKind::kKick, kYellow0)}),
            world::RolloutEnd::kLost);
}

TEST_F(RolloutJudgeEnds, AnOpponentHoldingTheBallForStealTimeIsLost) {
  // Yellow 0 just out of contact with the ball but within reach of it.
  SimWorld w(params_.sim, world::FieldGeometry{});
  w.add_robot(kBlue0, {-1, 0}, 0);
  w.add_robot(kYellow0, {0.114, 0}, kPi);
  w.place_ball({0, 0});
  const auto end = judge_until_end(w);
  EXPECT_EQ(end, world::RolloutEnd::kLost);
  EXPECT_NEAR(w.time(), params_.judge.steal_time, 2 * params_.sim.physics_dt);
}

TEST_F(RolloutJudgeEnds, TheBallOffTheFieldIsOut) {
  world_.place_ball({5, 0});
  RolloutJudge judge(params_, world::TeamColor::kBlue);
  EXPECT_EQ(judge.update(world_, {}), world::RolloutEnd::kOut);
}

TEST_F(RolloutJudgeEnds, AtTheHorizonTheNearestRobotWithinHolderDistanceKeepsIt) {
  SimWorld w(params_.sim, world::FieldGeometry{});
  w.add_robot(kBlue0, {0.15, 0}, kPi);
  w.add_robot(kYellow0, {-1, 0}, 0);
  w.place_ball({0, 0});
  const auto end = judge_until_end(w);
  EXPECT_EQ(end, world::RolloutEnd::kKept);
  EXPECT_NEAR(w.time(), params_.horizon, 2 * params_.sim.physics_dt);
}

TEST_F(RolloutJudgeEnds, AtTheHorizonABallNoRobotHoldsTimesOut) {
  SimWorld w(params_.sim, world::FieldGeometry{});
  w.add_robot(kBlue0, {1.0, 0}, kPi);  // nearest, but beyond holder_distance
  w.add_robot(kYellow0, {-1.5, 0}, 0);
  w.place_ball({0, 0});
  const auto end = judge_until_end(w);
  EXPECT_EQ(end, world::RolloutEnd::kTimeout);
}

// Within one (seed, key) every use of randomness has its own stream: a match's cameras
// (drawn for episode 0) do not share yellow's (team 0) pressing or robot draws.
TEST(RandomStreams, AMatchsCamerasTeamsAndStartDrawFromDistinctStreams) {
  const std::uint64_t seed = 7;
  std::set<std::uint64_t> seeds;
  int n = 0;
  auto add = [&](std::uint64_t key, Stream s, std::uint64_t offset = 0) {
    seeds.insert(stream_seed(seed, key, s, offset));
    ++n;
  };
  for (std::uint64_t c = 0; c < 8; ++c) add(0, Stream::kCamera, c);
  for (std::uint64_t team : {0u, 1u}) {
    add(team, Stream::kTeamPress);
    for (std::uint64_t id = 0; id < 11; ++id) add(team, Stream::kMatchRobot, id);
  }
  add(0, Stream::kMatchStart);
  add(0, Stream::kMatchSkills);
  EXPECT_EQ(seeds.size(), static_cast<std::size_t>(n));
}

TEST(RandomStreams, AnExperimentsAndARolloutsStreamsAreDistinct) {
  std::set<std::uint64_t> episode, rollout;
  for (Stream s : {Stream::kStartLayout, Stream::kRho, Stream::kRho2, Stream::kTaker})
    episode.insert(stream_seed(3, 5, s));
  for (std::uint64_t c = 0; c < 8; ++c) episode.insert(stream_seed(3, 5, Stream::kCamera, c));
  EXPECT_EQ(episode.size(), 12u);
  for (Stream s : {Stream::kRolloutJitter, Stream::kRolloutTakers, Stream::kRolloutSkills})
    rollout.insert(stream_seed(3, 5, s));
  for (std::uint64_t slot = 0; slot < 22; ++slot)
    rollout.insert(stream_seed(3, 5, Stream::kRolloutActor, slot));
  EXPECT_EQ(rollout.size(), 25u);
}

}  // namespace
}  // namespace skillscope::sim
