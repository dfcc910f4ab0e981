// `skillscope frames`, run as a user runs it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/run_command.h"
#include "tests/support/synthetic_vision.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }

std::string match_log(const testing::TempDir& dir) {
  testing::LogBuilder b;
  testing::VisionSimOptions o;
  o.seed = 3;
  o.duration = 2.0;
  o.receive_t0_ns = kT0;
  o.false_ball_probability = 0.1;
  bool refereed = false;
  testing::generate_vision(
      testing::match_like_scene(), o, [&](std::int64_t ns, const SSL_WrapperPacket& p) {
        if (!refereed && ns > kT0 + 500'000'000) {
          b.record(ns - 1, log::MessageType::kRefbox2013,
                   testing::make_referee(1, Referee::NORMAL_FIRST_HALF, Referee::FORCE_START, 2,
                                         "Yel", "Blu", 1, 0));
          refereed = true;
        }
        b.record(ns, log::MessageType::kVision2014, p);
      });
  for (int i = 0; i < 10; ++i) {
    auto t = testing::make_tracker("u1", "autoref", static_cast<std::uint32_t>(i), 1.0 + i * 0.01);
    auto* r = t.mutable_tracked_frame()->add_robots();
    r->mutable_robot_id()->set_id(4);
    r->mutable_robot_id()->set_team(YELLOW);
    r->mutable_pos()->set_x(1.25f);
    r->mutable_pos()->set_y(-0.5f);
    r->set_orientation(0.5f);
    b.record(kT0 + 600'000'000 + i * 10'000'000, log::MessageType::kVisionTracker2020, t);
  }
  return b.write_gzip(dir.file("match.log.gz"));
}

TEST(CliFrames, JsonLinesHoldBallRobotsRefereeAndFieldOnce) {
  testing::TempDir dir;
  const auto path = match_log(dir);
  auto r = run_command(bin() + " frames --json " + shell_quote(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  int n = 0, with_field = 0, refereed = 0;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["frame"].get<int>(), n);
    if (j.contains("field")) ++with_field;
    if (!j["referee"].is_null()) {
      ++refereed;
      EXPECT_EQ(j["referee"]["command"], "FORCE_START");
      EXPECT_EQ(j["referee"]["running"], true);
      EXPECT_EQ(j["referee"]["yellow"]["name"], "Yel");
    }
    if (n > 20) {
      EXPECT_FALSE(j["ball"].is_null());
      EXPECT_EQ(j["robots"].size(), 12u);
    }
    ++n;
  }
  EXPECT_EQ(n, 120);  // 2 s of 60 Hz camera cycles
  EXPECT_EQ(with_field, 1);
  EXPECT_GT(refereed, 80);
}

TEST(CliFrames, CsvHasOneRowPerObjectAndAHeader) {
  testing::TempDir dir;
  auto r = run_command(bin() + " frames --csv --from 1.0 --to 1.5 " + shell_quote(match_log(dir)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("frame,time_ns,t_capture_s,object,team,id,x_m,y_m", 0), 0u) << line;
  int rows = 0, balls = 0;
  while (std::getline(in, line)) {
    ++rows;
    if (line.find(",ball,") != std::string::npos) ++balls;
  }
  EXPECT_NEAR(balls, 30, 1);
  EXPECT_EQ(rows, balls * 13);
}

TEST(CliFrames, TwoRunsGiveIdenticalBytes) {
  testing::TempDir dir;
  const auto path = match_log(dir);
  for (const char* fmt : {"--json", "--csv", ""}) {
    auto a = run_command(bin() + " frames " + fmt + " " + shell_quote(path));
    auto b = run_command(bin() + " frames " + fmt + " " + shell_quote(path));
    ASSERT_EQ(a.exit_code, 0);
    EXPECT_FALSE(a.out.empty());
    EXPECT_EQ(a.out, b.out) << fmt;
  }
}

TEST(CliFrames, TrackedWorldUsesTrackerFrames) {
  testing::TempDir dir;
  const auto path = match_log(dir);
  auto r = run_command(bin() + " frames --json --world tracked:autoref " + shell_quote(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    ASSERT_EQ(j["robots"].size(), 1u);
    EXPECT_EQ(j["robots"][0]["x"].get<double>(), 1.25);
    ++n;
  }
  EXPECT_EQ(n, 10);
  auto missing = run_command(bin() + " frames --world tracked:other " + shell_quote(path));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("other"), std::string::npos);
}

TEST(CliFrames, BadWorldSpellingIsAUsageError) {
  testing::TempDir dir;
  auto r = run_command(bin() + " frames --world magic " + shell_quote(match_log(dir)));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fused"), std::string::npos);
}

TEST(CliFrames, DamagedLogKeepsFramesAndFails) {
  testing::TempDir dir;
  testing::LogBuilder b;
  for (int i = 0; i < 30; ++i) {
    b.record(kT0 + i * 16'666'667LL, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, static_cast<std::uint32_t>(i),
                                                                i / 60.0, {{0, 0}})));
  }
  b.record_header(kT0 + 31 * 16'666'667LL, 4, 1 << 30);  // absurd size: corruption
  auto r = run_command(bin() + " frames --csv " + shell_quote(b.write(dir.file("bad.log"))));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.log"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\n27,"), std::string::npos);  // frames before the damage are kept
}

}  // namespace
}  // namespace skillscope

namespace skillscope {
namespace {

// Robots without orientation, as some official logs have them: `frames` prints the heading
// and the angular velocity empty (CSV) or null (JSON), never a 0 the log did not give, and
// `info` says which fields were missing and how often.
std::string log_without_orientation(const testing::TempDir& dir) {
  testing::LogBuilder b;
  std::int64_t ts = kT0;
  for (std::uint32_t i = 0; i < 30; ++i) {
    auto frame = testing::make_detection_frame(0, i, 1.0 + i / 60.0, {{0, 0}}, {{2, 500, 0, 0}},
                                               {{1, -500, 0, 0}});
    for (auto& r : *frame.mutable_robots_yellow()) r.clear_orientation();
    b.record(ts += 16'666'667, log::MessageType::kVision2014, testing::make_vision(frame));
  }
  return b.write(dir.file("no_orientation.log"));
}

TEST(CliFrames, ARobotWithoutOrientationHasNoHeadingInCsvAndJson) {
  testing::TempDir dir;
  const std::string path = shell_quote(log_without_orientation(dir));
  auto csv = run_command(bin() + " frames --csv " + path);
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  int yellow = 0, blue = 0;
  std::istringstream lines(csv.out);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cols;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) cols.push_back(c);
    if (cols.size() < 13 || cols[3] != "robot") continue;
    if (cols[4] == "yellow") {
      ++yellow;
      EXPECT_EQ(cols[9], "") << line;   // heading_rad
      EXPECT_EQ(cols[12], "") << line;  // omega_radps
    } else {
      ++blue;
      EXPECT_NE(cols[9], "") << line;
    }
  }
  EXPECT_GT(yellow, 20);
  EXPECT_GT(blue, 20);
  auto json = run_command(bin() + " frames --json " + path);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  std::istringstream jl(json.out);
  int checked = 0;
  for (std::string line; std::getline(jl, line);) {
    const auto j = nlohmann::json::parse(line);
    if (!j.contains("robots")) continue;
    for (const auto& r : j["robots"]) {
      EXPECT_EQ(r["heading"].is_null(), r["team"] == "yellow") << r.dump();
      EXPECT_EQ(r["omega"].is_null(), r["team"] == "yellow") << r.dump();
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(CliInfo, SaysWhichOptionalFieldsTheLogLeftOutAndHowOften) {
  testing::TempDir dir;
  const std::string path = shell_quote(log_without_orientation(dir));
  auto text = run_command(bin() + " info " + path);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("robot.orientation: 30 of 60 robot detections (50.0%)"),
            std::string::npos)
      << text.out;
  auto json = run_command(bin() + " info --json " + path);
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["robot_detections"], 60);
  EXPECT_EQ(j["missing_fields"]["robot.orientation"], 30);
  EXPECT_EQ(j["missing_fields"]["ball.z"], 30);  // the test's detections give no height
  EXPECT_EQ(j["missing_fields"]["robot.height"], 60);
  EXPECT_FALSE(j["missing_fields"].contains("robot.robot_id")) << j["missing_fields"].dump();
}

}  // namespace
}  // namespace skillscope
