// The CLI's log commands, run as a user runs them.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::LogBuilder;
using testing::run_command;
using testing::shell_quote;
using testing::TempDir;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }

LogBuilder small_match() {
  LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i < 60; ++i) {
    b.record(kT0 + i * 16'666'667LL, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, i / 60.0, {{0, 0}})));
  }
  b.record(kT0 + 900'000'000, log::MessageType::kRefbox2013,
           testing::make_referee(1, Referee::NORMAL_FIRST_HALF, Referee::NORMAL_START, 3, "A", "B",
                                 2, 1));
  return b;
}

TEST(CliInfo, JsonHoldsTheSummaryFields) {
  TempDir dir;
  const auto path = small_match().write_gzip(dir.file("m.log.gz"));
  auto r = run_command(bin() + " info --json " + shell_quote(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format_version"], 1);
  EXPECT_EQ(j["compression"], "gzip");
  EXPECT_EQ(j["records"], 62);
  EXPECT_EQ(j["records_by_type"]["vision_2014"], 61);
  EXPECT_EQ(j["cameras"][0]["id"], 0);
  EXPECT_NEAR(j["cameras"][0]["frame_rate_hz"].get<double>(), 60.0, 1e-6);
  EXPECT_EQ(j["field"]["length_m"], 9.0);
  EXPECT_EQ(j["teams"]["yellow"], "A");
  EXPECT_EQ(j["final_score"]["blue"], 1);
  EXPECT_EQ(j["commands"]["NORMAL_START"], 1);
  EXPECT_EQ(j["has_index"], false);
  EXPECT_EQ(j["complete"], true);
}

TEST(CliInfo, TextNamesTeamsAndCameras) {
  TempDir dir;
  auto r = run_command(bin() + " info " + shell_quote(small_match().write(dir.file("m.log"))));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("yellow \"A\" vs blue \"B\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera 0: 60 frames"), std::string::npos) << r.out;
}

TEST(CliInfo, TruncatedLastRecordWarnsAndExitsZero) {
  TempDir dir;
  LogBuilder b = small_match();
  b.record_header(kT0 + 2'000'000'000, 4, 99).raw("abc");
  auto r = run_command(bin() + " info --json " + shell_quote(b.write(dir.file("t.log"))));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("warning: truncated last record"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["records"], 62);
}

TEST(CliInfo, CorruptRecordReportsWhatWasReadAndExitsOne) {
  TempDir dir;
  LogBuilder b = small_match();
  const std::size_t bad_offset = b.size();
  b.record_header(kT0 + 2'000'000'000, 4, -7).raw(std::string(40, 'x'));
  auto r = run_command(bin() + " info --json " + shell_quote(b.write(dir.file("c.log"))));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("at byte " + std::to_string(bad_offset)), std::string::npos) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["records"], 62);
  EXPECT_EQ(j["complete"], false);
}

TEST(CliInfo, MissingFileExitsOneNamingIt) {
  auto r = run_command(bin() + " info /nonexistent/x.log");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/x.log"), std::string::npos);
}

TEST(CliInfo, UsageErrorsExitTwo) {
  EXPECT_EQ(run_command(bin() + " info").exit_code, 2);
  EXPECT_EQ(run_command(bin() + " no-such-command").exit_code, 2);
  EXPECT_EQ(run_command(bin() + " --help").exit_code, 0);
}

TEST(CliIndex, WritesAnIndexedLogThatInfoRecognises) {
  TempDir dir;
  const auto in = small_match().write_gzip(dir.file("m.log.gz"));
  auto r =
      run_command(bin() + " index " + shell_quote(in) + " -o " + shell_quote(dir.file("i.log")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto info = run_command(bin() + " info --json " + shell_quote(dir.file("i.log")));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["has_index"], true);
  EXPECT_EQ(j["compression"], "none");
}

TEST(CliCut, WritesTheWindowAsAValidLog) {
  TempDir dir;
  const auto in = small_match().write(dir.file("m.log"));
  auto r = run_command(bin() + " cut " + shell_quote(in) + " --from 0.5 --to 0.75 -o " +
                       shell_quote(dir.file("c.log")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(
      run_command(bin() + " info --json " + shell_quote(dir.file("c.log"))).out);
  EXPECT_EQ(j["records_by_type"]["vision_2014"], 1 + 15);  // geometry context + frames 30..44
  EXPECT_EQ(j["field"]["width_m"], 6.0);
}

TEST(CliCut, BackwardsWindowIsAUsageError) {
  TempDir dir;
  const auto in = small_match().write(dir.file("m.log"));
  auto r = run_command(bin() + " cut " + shell_quote(in) + " --from 5 --to 1 -o " +
                       shell_quote(dir.file("c.log")));
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace skillscope

namespace skillscope {
namespace {

// The grSim recording in shared/data: a log no one on the team wrote.
TEST(CliInfo, ThirdPartyGrSimRecordingIsSummarised) {
  const std::string path = std::string(SKILLSCOPE_SHARED_DATA) + "/grsim_divB_s1_seed11.log.gz";
  if (!std::ifstream(path)) GTEST_SKIP() << "no " << path;
  auto r = testing::run_command(testing::shell_quote(SKILLSCOPE_BIN) + " info --json " +
                                testing::shell_quote(path));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["compression"], "gzip");
  EXPECT_EQ(j["records_by_type"]["vision_2014"], 18264);
  EXPECT_EQ(j["records_by_type"]["refbox_2013"], 714);
  ASSERT_EQ(j["cameras"].size(), 4u);
  for (const auto& c : j["cameras"]) EXPECT_NEAR(c["frame_rate_hz"].get<double>(), 60.0, 0.5);
  EXPECT_EQ(j["field"]["length_m"], 9.0);
  EXPECT_EQ(j["field"]["width_m"], 6.0);
  EXPECT_NEAR(j["duration_s"].get<double>(), 77.6, 0.1);
  EXPECT_EQ(j["complete"], true);
}

}  // namespace
}  // namespace skillscope
