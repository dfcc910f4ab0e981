#include "analyzers/kick_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/scripted_scene.h"

namespace skillscope::analyzers {
namespace {

using testing::ScriptedScene;
using world::TeamColor;

std::vector<KickEvent> detect(const std::vector<world::WorldFrame>& frames) {
  KickDetector d{default_analyzer_config().kick};
  std::vector<KickEvent> out;
  for (const auto& f : frames) {
    d.update(f);
    for (auto& k : d.take_kicks()) out.push_back(k);
  }
  d.flush();
  for (auto& k : d.take_kicks()) out.push_back(k);
  return out;
}

TEST(KickDetector, BallLeavingAlongTheHeadingFastIsOneKickByThatRobot) {
  ScriptedScene s;
  s.add(TeamColor::kYellow, 4, {1, 1}, 0.5);
  s.attach(TeamColor::kYellow, 4);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  const Timestamp kick_time = frames.back().time;
  s.kick(3.0);
  s.run(1.0, frames);
  auto kicks = detect(frames);
  ASSERT_EQ(kicks.size(), 1u);
  EXPECT_EQ(kicks[0].kicker.team, TeamColor::kYellow);
  EXPECT_EQ(kicks[0].kicker.id, 4u);
  EXPECT_NEAR(kicks[0].direction, 0.5, 0.02);
  EXPECT_NEAR(kicks[0].speed, 3.0, 0.1);
  EXPECT_LE(std::abs((kicks[0].time - kick_time).to_seconds()), 1.0 / 60 + 1e-9);
  EXPECT_FALSE(kicks[0].chip);
}

TEST(KickDetector, DribblingAlongIsNoKick) {
  ScriptedScene s;
  auto& r = s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.attach(TeamColor::kBlue, 1);
  r.vel = {1.0, 0};
  std::vector<world::WorldFrame> frames;
  s.run(1.5, frames);
  EXPECT_TRUE(detect(frames).empty());
}

TEST(KickDetector, BallRollingPastARobotSidewaysIsNoKick) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);  // faces +x
  s.ball().pos = {0.0, 0.11};
  s.ball().vel = {0, 2.0};  // rolls away to the robot's left
  std::vector<world::WorldFrame> frames;
  s.run(0.6, frames);
  EXPECT_TRUE(detect(frames).empty());
}

TEST(KickDetector, SlowPushIsNoKick) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.3, frames);
  s.kick(0.4);
  s.run(1.0, frames);
  EXPECT_TRUE(detect(frames).empty());
}

TEST(KickDetector, BallBouncingOffTheFrontSlowerThanItCameIsNoKick) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);  // faces +x, toward the incoming ball
  s.ball().pos = {1.0, 0.0};
  s.ball().vel = {-2.0, 0};
  std::vector<world::WorldFrame> frames;
  s.run(1.2, frames, [](ScriptedScene& sc, double) {
    if (sc.ball().pos.x() < 0.11 && sc.ball().vel.x() < 0)
      sc.ball().vel = {0.9, 0};  // restitution about 0.45
  });
  EXPECT_TRUE(detect(frames).empty());
}

TEST(KickDetector, BallBouncingOffARobotDrivingIntoItIsNoKick) {
  ScriptedScene s;
  auto& r = s.add(TeamColor::kBlue, 1, {0, 0}, 0);  // faces the ball, drives into it
  r.vel = {0.9, 0};
  s.ball().pos = {1.0, 0.0};
  s.ball().vel = {-1.6, 0};
  std::vector<world::WorldFrame> frames;
  s.run(1.2, frames, [](ScriptedScene& sc, double) {
    const auto& me = sc.robot(TeamColor::kBlue, 1);
    if ((sc.ball().pos - me.pos).norm() < 0.105 && sc.ball().vel.x() < 0)
      sc.ball().vel = {1.3, 0.1};
  });
  EXPECT_TRUE(detect(frames).empty());
}

TEST(KickDetector, OneTouchRedirectFasterThanTheArrivalIsAKick) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.ball().pos = {1.0, 0.0};
  s.ball().vel = {-2.0, 0};
  std::vector<world::WorldFrame> frames;
  s.run(1.2, frames, [](ScriptedScene& sc, double) {
    if (sc.ball().pos.x() < 0.11 && sc.ball().vel.x() < 0) sc.ball().vel = {4.0, 0};
  });
  const auto kicks = detect(frames);
  ASSERT_EQ(kicks.size(), 1u);
  EXPECT_EQ(kicks[0].kicker.id, 1u);
  EXPECT_NEAR(kicks[0].direction, 0.0, 0.05);
}

TEST(KickDetector, TwoKicksOfTwoRobotsAreTwoEvents) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, 3.14159265);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.3, frames);
  s.kick(2.5);
  s.run(1.5, frames);  // robot 2 catches it
  s.kick(2.5);
  s.run(1.0, frames);
  auto kicks = detect(frames);
  ASSERT_EQ(kicks.size(), 2u);
  EXPECT_EQ(kicks[0].kicker.id, 1u);
  EXPECT_EQ(kicks[1].kicker.id, 2u);
}

TEST(KickDetector, ReplayedTimelineFindsEveryKickWithBoundedHistory) {
  ScriptedScene s;
  s.add(TeamColor::kYellow, 4, {1, 1}, 0.5);
  s.attach(TeamColor::kYellow, 4);
  std::vector<world::WorldFrame> once;
  s.run(0.5, once);
  s.kick(3.0);
  s.run(1.0, once);
  // The same stretch three times, as in a log concatenated with itself: time goes back.
  KickDetector d{default_analyzer_config().kick};
  std::size_t kicks = 0, most = 0;
  for (int copy = 0; copy < 3; ++copy) {
    for (const auto& f : once) {
      d.update(f);
      kicks += d.take_kicks().size();
      most = std::max(most, d.buffered_samples());
    }
  }
  d.flush();
  kicks += d.take_kicks().size();
  EXPECT_EQ(kicks, 3u);
  EXPECT_LT(most, once.size());  // never the whole history
}

}  // namespace
}  // namespace skillscope::analyzers
