// The fusion when vision misbehaves: occlusion, false balls, duplicates, reordering, gaps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/world_test_util.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::world {
namespace {

using testing::BallTruth;
using testing::RobotTruth;
using testing::SyntheticScene;
using testing::VisionSimOptions;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

TEST(FusionRobustness, BallHiddenUnderRobotForPointThreeSecondsFollowsTheRobot) {
  // A robot drives a circle with the ball on its dribbler; from t = 3.0 to 3.3 the ball is
  // under the robot's hood and no camera sees it.
  SyntheticScene scene;
  auto robot = [](double t) {
    return testing::circle_robot(TeamColor::kBlue, 1, {1.0, 1.0}, 0.8, 1.0, 0.0, 0.0, t);
  };
  scene.robots.push_back(robot);
  scene.ball = [&](double t) -> std::optional<BallTruth> {
    const RobotTruth r = robot(t);
    BallTruth b;
    const Eigen::Vector2d dir(std::cos(r.heading), std::sin(r.heading));
    b.pos = r.pos + 0.08 * dir;
    b.vel = r.vel + 0.08 * r.omega * Eigen::Vector2d(-dir.y(), dir.x());
    b.visible = t < 3.0 || t >= 3.3;
    return b;
  };
  VisionSimOptions o;
  o.seed = 21;
  o.duration = 4.0;
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::add_vision(b, scene, o);
  auto run = testing::run_world(b.write(dir.file("hidden.log")));
  double worst_hidden = 0, worst_after = 0;
  int hidden_frames = 0;
  for (const auto& f : run.frames) {
    if (f.t_capture < o.t_start + 0.2) continue;
    ASSERT_TRUE(f.ball.has_value()) << "t " << f.t_capture;
    const double err = (f.ball->pos - scene.ball(f.t_capture)->pos).norm();
    if (f.t_capture >= 3.0 && f.t_capture < 3.3) {
      EXPECT_FALSE(f.ball->seen);
      worst_hidden = std::max(worst_hidden, err);
      ++hidden_frames;
    } else if (f.t_capture >= 3.4) {
      EXPECT_TRUE(f.ball->seen);
      worst_after = std::max(worst_after, err);
    }
  }
  std::printf("hidden ball: largest error %.1f mm while hidden (%d frames), %.1f mm after\n",
              worst_hidden * 1000, hidden_frames, worst_after * 1000);
  EXPECT_GE(hidden_frames, 17);
  EXPECT_LE(worst_hidden, 0.03);  // carried along with the robot
  EXPECT_LE(worst_after, 0.012);
}

double worst_ball_error(const testing::TwoPhaseKick& kick, double false_from, double check_from) {
  SyntheticScene scene;
  scene.ball = [&](double t) { return std::optional(kick.at(t)); };
  scene.static_false_balls = {{3.0, -2.0}, {-3.5, 2.2}};  // reflections that never move
  scene.static_false_from = false_from;
  VisionSimOptions o;
  o.seed = 22;
  o.duration = 5.0;
  o.false_ball_probability = 0.5;  // plus a random candidate in half the packets
  o.ball_drop_probability = 0.05;
  testing::TempDir dir;
  testing::LogBuilder b;
  testing::add_vision(b, scene, o);
  auto run = testing::run_world(b.write(dir.file("false.log")));
  double worst = 0;
  for (const auto& f : run.frames) {
    if (f.t_capture < check_from) continue;
    EXPECT_TRUE(f.ball.has_value());
    if (f.ball) worst = std::max(worst, (f.ball->pos - kick.at(f.t_capture).pos).norm());
  }
  return worst;
}

testing::TwoPhaseKick kick_at_two_seconds() {
  testing::TwoPhaseKick kick;
  kick.t0 = 2.0;
  kick.p0 = {-1.0, 0.5};
  kick.v0 = {2.5, -0.5};
  return kick;
}

TEST(FusionRobustness, FalseBallCandidatesFarFromTheBallAreIgnored) {
  // Reflections show up once the ball is tracked; random candidates flicker all along.
  const double worst = worst_ball_error(kick_at_two_seconds(), 1.5, 1.1);
  std::printf("false candidates: largest ball error %.1f mm\n", worst * 1000);
  EXPECT_LE(worst, 0.02);
}

TEST(FusionRobustness, StaticFalseBallsPresentFromTheStartLoseToTheBallOnceItMoves) {
  // With three still candidates from the first frame nothing tells the ball apart; once
  // one of them rolls away, it is the ball.
  const auto kick = kick_at_two_seconds();
  const double worst = worst_ball_error(kick, 0.0, kick.t0 + 0.2);
  std::printf(
      "false candidates from the start: largest ball error %.1f mm from 0.2 s after the kick\n",
      worst * 1000);
  EXPECT_LE(worst, 0.02);
}

// A single-camera log of one robot at rest and the ball rolling at 1 m/s along x.
struct SimpleVision {
  double t = 0;
  std::uint32_t frame = 0;
};
SSL_WrapperPacket simple_packet(std::uint32_t frame, double t, std::uint32_t camera = 0) {
  return testing::make_vision(
      testing::make_detection_frame(camera, frame, t, {{1000.0 * t, 0}}, {{2, 500, -500, 0.5}}));
}

TEST(FusionRobustness, DuplicateAndReorderedPacketsGiveTheSameFrames) {
  testing::TempDir dir;
  testing::LogBuilder clean, messy;
  std::vector<std::pair<std::int64_t, SSL_WrapperPacket>> packets;
  for (std::uint32_t i = 0; i < 120; ++i) {
    const double t = 1.0 + i / 60.0;
    for (std::uint32_t cam = 0; cam < 2; ++cam) {
      packets.emplace_back(kT0 + static_cast<std::int64_t>(i) * 16'666'667 + cam * 1000,
                           simple_packet(i, t, cam));
    }
  }
  for (const auto& [ts, p] : packets) clean.record(ts, log::MessageType::kVision2014, p);
  for (std::size_t i = 0; i < packets.size(); ++i) {
    // Swap the two cameras of every 5th cycle and repeat every 7th packet.
    const std::size_t j = (i / 2) % 5 == 0 ? (i % 2 == 0 ? i + 1 : i - 1) : i;
    messy.record(packets[j].first, log::MessageType::kVision2014, packets[j].second);
    if (i % 7 == 3)
      messy.record(packets[j].first, log::MessageType::kVision2014, packets[j].second);
  }
  auto a = testing::run_world(clean.write(dir.file("clean.log")));
  auto b = testing::run_world(messy.write(dir.file("messy.log")));
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_GT(b.stats.fusion.duplicates, 10u);
  EXPECT_FALSE(b.problems.empty());
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    ASSERT_EQ(a.frames[i].t_capture, b.frames[i].t_capture);
    ASSERT_EQ(a.frames[i].ball.has_value(), b.frames[i].ball.has_value());
    if (a.frames[i].ball) {
      EXPECT_EQ(a.frames[i].ball->pos, b.frames[i].ball->pos) << i;
    }
    EXPECT_EQ(a.frames[i].robots.size(), b.frames[i].robots.size());
  }
}

TEST(FusionRobustness, LatePacketIsDroppedAndVisionClockRestartResetsTracks) {
  testing::TempDir dir;
  testing::LogBuilder b;
  std::int64_t ts = kT0;
  for (std::uint32_t i = 0; i < 60; ++i)
    b.record(ts += 16'666'667, log::MessageType::kVision2014, simple_packet(i, 1.0 + i / 60.0));
  b.record(ts += 1000, log::MessageType::kVision2014, simple_packet(30, 1.5));  // late
  for (std::uint32_t i = 0; i < 60; ++i)
    b.record(ts += 16'666'667, log::MessageType::kVision2014, simple_packet(i, 0.1 + i / 60.0));
  auto run = testing::run_world(b.write(dir.file("restart.log")));
  EXPECT_EQ(run.stats.fusion.late, 1u);
  EXPECT_EQ(run.stats.fusion.resets, 1u);
  bool named = false;
  for (const auto& p : run.problems)
    named = named || p.message.find("went back") != std::string::npos;
  EXPECT_TRUE(named);
  // After the reset the ball track restarts at the new position instead of jumping.
  const auto& last = run.frames.back();
  ASSERT_TRUE(last.ball.has_value());
  EXPECT_NEAR(last.ball->pos.x(), 0.1 + 59 / 60.0, 0.01);
  EXPECT_NEAR(last.ball->vel.x(), 1.0, 0.1);
}

TEST(FusionRobustness, RobotMissingForSomeFramesKeepsItsTrackThenIsDropped) {
  testing::TempDir dir;
  testing::LogBuilder b;
  std::int64_t ts = kT0;
  for (std::uint32_t i = 0; i < 240; ++i) {
    const double t = 1.0 + i / 60.0;
    std::vector<testing::RobotDet> yellow;
    // Robot 4 drives at 1 m/s; it is missing for 0.3 s from t = 1.5 and gone after t = 2.5.
    if ((t < 1.5 || t >= 1.8) && t < 2.5) yellow.push_back({4, 1000.0 * (t - 1.0), 0, 0});
    yellow.push_back({6, -1000, -1000, 1.0});
    b.record(ts += 16'666'667, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, t, {}, yellow)));
  }
  auto run = testing::run_world(b.write(dir.file("gap.log")));
  bool saw_unseen = false;
  for (const auto& f : run.frames) {
    const auto r = f.robot(TeamColor::kYellow, 4);
    if (f.t_capture > 1.55 && f.t_capture < 1.8) {
      ASSERT_TRUE(r.has_value()) << f.t_capture;
      EXPECT_FALSE((*r)->seen);
      EXPECT_GT((*r)->age.to_seconds(), 0.0);
      // Coasts for max_extrapolation_s, then holds: never far from the last sighting.
      EXPECT_LE(std::abs((*r)->pos.x() - 0.5), 0.15);
      saw_unseen = true;
    }
    if (f.t_capture > 1.85 && f.t_capture < 2.5) {
      ASSERT_TRUE(r.has_value());
      EXPECT_TRUE((*r)->seen);
      EXPECT_NEAR((*r)->pos.x(), f.t_capture - 1.0, 0.02);
    }
    if (f.t_capture > 3.6) {
      EXPECT_FALSE(r.has_value()) << "dropped after the lost timeout";
    }
    EXPECT_TRUE(f.robot(TeamColor::kYellow, 6).has_value() || f.t_capture < 1.02);
  }
  EXPECT_TRUE(saw_unseen);
}

TEST(FusionRobustness, BallAboveTheGroundIsStillTracked) {
  testing::TempDir dir;
  testing::LogBuilder b;
  std::int64_t ts = kT0;
  for (std::uint32_t i = 0; i < 60; ++i) {
    const double t = 1.0 + i / 60.0;
    auto f = testing::make_detection_frame(0, i, t, {{1000.0 * (t - 1), 0}});
    f.mutable_balls(0)->set_z(200);
    b.record(ts += 16'666'667, log::MessageType::kVision2014, testing::make_vision(f));
  }
  auto run = testing::run_world(b.write(dir.file("z.log")));
  ASSERT_FALSE(run.frames.empty());
  ASSERT_TRUE(run.frames.back().ball.has_value());
  EXPECT_NEAR(run.frames.back().ball->z, 0.2, 1e-6);
  EXPECT_NEAR(run.frames.back().ball->vel.x(), 1.0, 0.1);
}

TEST(FusionRobustness, RobotSeenAtTwoPlacesKeepsTheConsistentOne) {
  testing::TempDir dir;
  testing::LogBuilder b;
  std::int64_t ts = kT0;
  for (std::uint32_t i = 0; i < 60; ++i) {
    const double t = 1.0 + i / 60.0;
    std::vector<testing::RobotDet> blue = {{3, 0, 0, 0}};
    if (i > 20 && i % 3 == 0) blue.push_back({3, 2500, 1500, 2.0});  // a misread id elsewhere
    b.record(ts += 16'666'667, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, t, {}, {}, blue)));
  }
  auto run = testing::run_world(b.write(dir.file("twice.log")));
  for (const auto& f : run.frames) {
    const auto r = f.robot(TeamColor::kBlue, 3);
    if (!r) continue;
    EXPECT_LE((*r)->pos.norm(), 0.01) << f.t_capture;
  }
}

}  // namespace
}  // namespace skillscope::world
