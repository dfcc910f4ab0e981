// Bad objects in a camera frame (detection_checks.h), alone and through a whole log: a
// warning naming the record's offset, the frame kept minus the bad object, nothing invented.
#include "core/world/detection_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"
#include "tests/support/world_test_util.h"

namespace skillscope::world {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

RobotDetection robot(TeamColor team, std::uint32_t id, double x, double y) {
  RobotDetection r;
  r.team = team;
  r.id = id;
  r.pos = {x, y};
  r.heading = 0.0;
  return r;
}

TEST(DetectionChecks, DropsNonFiniteBallsAndRobotsAndIdsAboveFifteenKeepingTheRest) {
  CameraFrame f;
  f.camera_id = 2;
  f.frame_number = 7;
  f.balls.push_back({{0.1, 0.2}, std::nullopt, 0.9});
  f.balls.push_back({{kNaN, 0.2}, std::nullopt, 0.9});
  f.balls.push_back(
      {{0.3, 0.2}, std::optional<double>(std::numeric_limits<double>::infinity()), 0.9});
  f.robots = {robot(TeamColor::kBlue, 1, 1, 1), robot(TeamColor::kBlue, 16, 2, 2),
              robot(TeamColor::kYellow, 3, kNaN, 0), robot(TeamColor::kYellow, 15, 3, 3)};
  f.robots[3].heading = 0.5;
  auto with_bad_heading = robot(TeamColor::kYellow, 4, 0, 0);
  with_bad_heading.heading = kNaN;
  f.robots.push_back(with_bad_heading);
  std::vector<std::string> warnings;
  const auto c = check_detections(f, [&](const std::string& m) { warnings.push_back(m); });
  EXPECT_EQ(c.dropped, 5u);
  EXPECT_FALSE(c.frame_dropped);
  ASSERT_EQ(f.balls.size(), 1u);
  EXPECT_DOUBLE_EQ(f.balls[0].pos.x(), 0.1);
  ASSERT_EQ(f.robots.size(), 2u);
  EXPECT_EQ(f.robots[0].id, 1u);
  EXPECT_EQ(f.robots[1].id, 15u);
  EXPECT_DOUBLE_EQ(*f.robots[1].heading, 0.5);  // the good ones are untouched
  ASSERT_EQ(warnings.size(), 5u);
  EXPECT_NE(warnings[0].find("camera 2 frame 7"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[2].find("blue robot id 16 is above 15"), std::string::npos) << warnings[2];
}

TEST(DetectionChecks, ReportsATeamsIdSeenTwiceAndKeepsBothForTheTracker) {
  CameraFrame f;
  f.robots = {robot(TeamColor::kBlue, 3, 0, 0), robot(TeamColor::kYellow, 3, 1, 1),
              robot(TeamColor::kBlue, 3, 2.5, 1.5)};
  std::vector<std::string> warnings;
  const auto c = check_detections(f, [&](const std::string& m) { warnings.push_back(m); });
  EXPECT_EQ(c.duplicate_ids, 1u);
  EXPECT_EQ(c.dropped, 0u);
  EXPECT_EQ(f.robots.size(), 3u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("blue robot 3 is detected twice"), std::string::npos);
}

TEST(DetectionChecks, AFrameWithoutAFiniteCaptureTimeIsDropped) {
  CameraFrame f;
  f.t_capture = kNaN;
  f.robots = {robot(TeamColor::kBlue, 1, 0, 0)};
  int warned = 0;
  EXPECT_TRUE(check_detections(f, [&](const std::string&) { ++warned; }).frame_dropped);
  EXPECT_EQ(warned, 1);
}

// A log whose frame 10 holds a NaN robot, an id of 20 and a ball at infinity besides the
// good ones: a warning each with that record's offset, and the fused frames go on.
TEST(DetectionChecks, ALogWithBadObjectsWarnsAtTheirOffsetAndKeepsTheGoodOnes) {
  testing::TempDir dir;
  testing::LogBuilder b;
  std::int64_t ts = kT0;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < 30; ++i) {
    const double t = 1.0 + i / 60.0;
    std::vector<testing::RobotDet> blue = {{1, 500, 0, 0}};
    std::vector<testing::BallDet> balls = {{0, 0}};
    if (i == 10) {
      blue.push_back({2, kNaN, 0, 0});
      blue.push_back({20, 1000, 1000, 0});
      balls.push_back({inf, 0});
    }
    b.record(ts += 16'666'667, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, t, balls, {}, blue)));
  }
  auto run = testing::run_world(b.write(dir.file("bad.log")));
  std::vector<Error> bad;
  for (const auto& e : run.problems) {
    if (e.message.find("camera 0 frame 10") != std::string::npos) bad.push_back(e);
  }
  ASSERT_EQ(bad.size(), 3u);
  for (const auto& e : bad) {
    EXPECT_EQ(e.severity, Severity::kWarning);
    ASSERT_TRUE(e.offset.has_value());
    EXPECT_EQ(*e.offset, bad.front().offset.value());
  }
  EXPECT_GE(run.frames.size(), 28u);
  for (const auto& f : run.frames) {
    if (f.t_capture < 1.1) continue;  // the tracks are confirmed over the first frames
    EXPECT_TRUE(f.robot(TeamColor::kBlue, 1).has_value()) << f.t_capture;
    EXPECT_FALSE(f.robot(TeamColor::kBlue, 2).has_value());
    EXPECT_FALSE(f.robot(TeamColor::kBlue, 20).has_value());
    ASSERT_TRUE(f.ball.has_value());
    EXPECT_TRUE(std::isfinite(f.ball->pos.x()));
    EXPECT_LT(f.ball->pos.norm(), 0.05);
  }
}

TEST(DetectionChecks, AFieldThatChangesSizeMidLogIsAWarningAndTheNewFieldIsUsed) {
  testing::TempDir dir;
  testing::LogBuilder b;
  std::int64_t ts = kT0;
  b.record(ts, log::MessageType::kVision2014, testing::make_geometry(9000, 6000));
  for (std::uint32_t i = 0; i < 20; ++i) {
    if (i == 10)
      b.record(ts += 1000, log::MessageType::kVision2014, testing::make_geometry(12000, 9000));
    b.record(ts += 16'666'667, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, 1.0 + i / 60.0, {{0, 0}})));
  }
  auto run = testing::run_world(b.write(dir.file("field.log")));
  int changes = 0;
  for (const auto& e : run.problems) {
    if (e.message.find("the field changed size from 9.000 x 6.000 m to 12.000 x 9.000 m") !=
        std::string::npos) {
      ++changes;
      EXPECT_TRUE(e.offset.has_value());
      EXPECT_EQ(e.severity, Severity::kWarning);
    }
  }
  EXPECT_EQ(changes, 1);
  ASSERT_FALSE(run.frames.empty());
  EXPECT_DOUBLE_EQ(run.frames.front().field.length, 9.0);
  EXPECT_DOUBLE_EQ(run.frames.back().field.length, 12.0);
}

}  // namespace
}  // namespace skillscope::world
