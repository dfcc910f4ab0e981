// `skillscope decisions` and `skillscope config`, run as a user runs them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/angles.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;
using testing::TempDir;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }

// Four seconds at 60 Hz: yellow 0 dribbles toward +x with the ball on its dribbler while
// blue 1 closes in from ahead; yellow 1 waits up field; blue 0 keeps goal.
std::string dribble_log(const TempDir& dir) {
  testing::LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  b.record(kT0 + 1'000'000, log::MessageType::kRefbox2013,
           testing::make_referee(1, Referee::NORMAL_FIRST_HALF, Referee::FORCE_START, 1));
  for (int i = 0; i < 240; ++i) {
    const double t = i / 60.0;
    const double x = -1500 + 500 * t, heading = 0.5 * std::sin(1.3 * t);
    const double bx = x + 95 * std::cos(heading), by = 95 * std::sin(heading);
    const double ox = 1200 - 450 * t, oy = 250 * std::cos(t);
    auto frame =
        testing::make_detection_frame(0, i, t, {{bx, by}}, {{0, x, 0, heading}, {1, 1500, 1800, 0}},
                                      {{0, -4300, 0, 0}, {1, ox, oy, kPi}});
    b.record(kT0 + 2'000'000 + static_cast<std::int64_t>(t * 1e9), log::MessageType::kVision2014,
             testing::make_vision(frame));
  }
  return b.write(dir.file("dribble.log"));
}

// Two seconds of yellow 0 holding the ball facing +x, then a 4 m/s pass to yellow 1 at
// (2.5, 0) that it receives; blue 1 stands off to the side.
std::string pass_log(const TempDir& dir) {
  testing::LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  b.record(kT0 + 1'000'000, log::MessageType::kRefbox2013,
           testing::make_referee(1, Referee::NORMAL_FIRST_HALF, Referee::FORCE_START, 1));
  double bx = -405, by = 0, v = 0;
  for (int i = 0; i < 240; ++i) {
    const double t = i / 60.0;
    if (t >= 2.0 && bx < 2400) {
      if (v == 0) v = 4000;
      bx += v / 60.0;
      v = std::max(1000.0, v - 500.0 / 60.0);
    }
    auto frame =
        testing::make_detection_frame(0, i, t, {{bx, by}}, {{0, -500, 0, 0}, {1, 2500, 0, kPi}},
                                      {{0, -4300, 0, 0}, {1, 0, 1500, 0}});
    b.record(kT0 + 2'000'000 + static_cast<std::int64_t>(t * 1e9), log::MessageType::kVision2014,
             testing::make_vision(frame));
  }
  return b.write(dir.file("pass.log"));
}

TEST(CliDecisions, CsvHasAHeaderAndOneRowPerCarrierFrame) {
  TempDir dir;
  const auto log = dribble_log(dir);
  auto r = run_command(bin() + " decisions --csv " + shell_quote(log));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("frame,t,team,robot,claim,target", 0), 0u) << line;
  int rows = 0;
  while (std::getline(in, line)) {
    // Yellow 0 dribbles the ball; blue 1 gets a row only while it is near enough to go for it.
    const bool yellow = line.find(",yellow,0,holds,") != std::string::npos;
    const bool blue = line.find(",blue,1,approaches,") != std::string::npos;
    EXPECT_TRUE(yellow || blue) << line;
    if (yellow) ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_NE(r.err.find("decisions"), std::string::npos);
}

TEST(CliDecisions, TwoRunsAndAnyJobCountGiveIdenticalBytes) {
  TempDir dir;
  const auto log = dribble_log(dir);
  auto a = run_command(bin() + " decisions --json --jobs 1 " + shell_quote(log));
  auto b = run_command(bin() + " decisions --json --jobs 1 " + shell_quote(log));
  auto c = run_command(bin() + " decisions --json --jobs 2 " + shell_quote(log));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out, c.out);
  std::istringstream in(a.out);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  auto j = nlohmann::json::parse(line);
  EXPECT_EQ(j["team"], "yellow");
  EXPECT_TRUE(j.contains("E") && j.contains("d_rho") && j.contains("d_T") && j.contains("command"));
  EXPECT_EQ(j["config_hash"].get<std::string>().size(), 16u);
}

TEST(CliDecisions, TeamAndWindowNarrowTheRows) {
  TempDir dir;
  const auto log = dribble_log(dir);
  auto blue = run_command(bin() + " decisions --csv --team blue " + shell_quote(log));
  ASSERT_EQ(blue.exit_code, 0) << blue.err;
  {
    std::istringstream in(blue.out);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line))
      EXPECT_NE(line.find(",blue,1,approaches,"), std::string::npos) << line;
  }
  auto all = run_command(bin() + " decisions --json " + shell_quote(log));
  auto part = run_command(bin() + " decisions --json --from 1 --to 2 " + shell_quote(log));
  ASSERT_EQ(part.exit_code, 0) << part.err;
  EXPECT_FALSE(part.out.empty());
  EXPECT_NE(all.out.find(part.out), std::string::npos);
  EXPECT_LT(part.out.size(), all.out.size() / 2);
}

TEST(CliDecisions, ConfigChangesTheHashAndBadConfigFails) {
  TempDir dir;
  const auto log = dribble_log(dir);
  const auto good = dir.file("v.pbtxt");
  std::ofstream(good) << "skills { sda { delta: 0.9 } }\n";
  auto d = run_command(bin() + " decisions --json " + shell_quote(log));
  auto v = run_command(bin() + " decisions --json --config " + shell_quote(good) + " " +
                       shell_quote(log));
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(d.out, v.out);
  const auto bad = dir.file("bad.pbtxt");
  std::ofstream(bad) << "skills { sda { m_exit: -1 } }\n";
  auto b = run_command(bin() + " decisions --config " + shell_quote(bad) + " " + shell_quote(log));
  EXPECT_EQ(b.exit_code, 1);
  EXPECT_NE(b.err.find("skills.sda.m_exit"), std::string::npos) << b.err;
}

TEST(CliDecisions, HindsightTargetsAreTheNextKicksDestination) {
  TempDir dir;
  const auto log = pass_log(dir);
  auto r = run_command(bin() + " decisions --json --target hindsight " + shell_quote(log));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    if (j["robot"] != 0) continue;
    ++rows;
    EXPECT_EQ(j["target"]["kind"], "pass") << line;
    EXPECT_EQ(j["target"]["receiver"], 1);
    EXPECT_NEAR(j["target"]["x"].get<double>(), 2.4, 0.2) << line;
    EXPECT_NEAR(j["target"]["y"].get<double>(), 0.0, 0.05);
    EXPECT_LE(j["t"].get<double>(), 2.1);  // only before the kick
  }
  EXPECT_GT(rows, 60);
}

TEST(CliDecisions, MissingLogFails) {
  auto r = run_command(bin() + " decisions /nonexistent/x.log");
  EXPECT_EQ(r.exit_code, 1);
}

TEST(CliConfig, DefaultsPrintEveryParameterAndCheckAcceptsThem) {
  TempDir dir;
  auto d = run_command(bin() + " config --defaults");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("alpha_deg: 40"), std::string::npos);
  EXPECT_NE(d.out.find("sim {"), std::string::npos);
  EXPECT_NE(d.out.find("backspin_speed: 2"), std::string::npos);
  const auto path = dir.file("defaults.pbtxt");
  std::ofstream(path) << d.out;
  auto c = run_command(bin() + " config --check " + shell_quote(path));
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("ok"), std::string::npos);
}

TEST(CliConfig, CheckRejectsUnknownFieldsNamingThem) {
  TempDir dir;
  const auto path = dir.file("bad.pbtxt");
  std::ofstream(path) << "skills { dribble { alpha: 40 } }\n";
  auto c = run_command(bin() + " config --check " + shell_quote(path));
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.err.find("alpha"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find(path), std::string::npos);
}

TEST(CliConfig, CheckRejectsAnOutOfRangeSimFieldNamingIt) {
  TempDir dir;
  const auto path = dir.file("bad.pbtxt");
  std::ofstream(path) << "sim { dribbler { width: -0.01 } }\n";
  auto c = run_command(bin() + " config --check " + shell_quote(path));
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.err.find("sim.dribbler.width"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find(path), std::string::npos);
}

}  // namespace
}  // namespace skillscope

namespace skillscope {
namespace {

TEST(CliConfig, CheckValidatesTheAnalyzersPartToo) {
  testing::TempDir dir;
  const auto path = dir.file("bad.pbtxt");
  std::ofstream(path) << "analyzers { kick { end_radius: 0.05 } }\n";
  auto c = testing::run_command(testing::shell_quote(SKILLSCOPE_BIN) + " config --check " +
                                testing::shell_quote(path));
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.err.find("analyzers.kick.end_radius"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace skillscope

namespace skillscope {
namespace {

// The third-party grSim recording: real fused frames, scripted passes and shots.
TEST(CliDecisions, GrsimRecordingIsThreadCountIndependentAndUsesEverySkill) {
  const std::string path = std::string(SKILLSCOPE_SHARED_DATA) + "/grsim_divB_s1_seed11.log.gz";
  if (!std::ifstream(path)) GTEST_SKIP() << "no " << path;
  const std::string bin = testing::shell_quote(SKILLSCOPE_BIN);
  const std::string args = " decisions --csv --target hindsight " + testing::shell_quote(path);
  auto one = testing::run_command(bin + args + " --jobs 1");
  auto three = testing::run_command(bin + args + " --jobs 3");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, three.out);
  for (const char* skill : {",K,", ",AnotD,", ",DR,", ",DM,"}) {
    EXPECT_NE(one.out.find(skill), std::string::npos) << skill;
  }
}

}  // namespace
}  // namespace skillscope
