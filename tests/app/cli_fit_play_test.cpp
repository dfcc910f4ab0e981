// `skillscope fit-play`: the part it writes is a config the other commands accept, a log
// without possessions fits nothing and says so, bad inputs name themselves.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }
const std::string kSample = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliFitPlay, ThePartItWritesIsAConfigThatSimMatchPlays) {
  TempDir dir;
  const std::string part = dir.file("fitted.pbtxt");
  auto r = run_command(bin() + " fit-play " + shell_quote(kSample) + " -o " + shell_quote(part));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("yellow:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max_speed"), std::string::npos) << r.out;
  const std::string text = read(part);
  EXPECT_NE(text.find("match {"), std::string::npos) << text;
  EXPECT_EQ(run_command(bin() + " config --check " + shell_quote(part)).exit_code, 0);
  auto m = run_command(bin() + " sim match --duration 3 --seed 2 --blue-config " +
                       shell_quote(part) + " -o " + shell_quote(dir.file("m.log")) + " --truth " +
                       shell_quote(dir.file("m.json")));
  EXPECT_EQ(m.exit_code, 0) << m.err;
}

TEST(CliFitPlay, JsonNamesEveryParameterAndWhetherItIsWritten) {
  auto r = run_command(bin() + " fit-play " + shell_quote(kSample) + " --team blue --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["teams"].size(), 1u);
  EXPECT_EQ(j["teams"][0]["team"], "blue");
  bool speed = false;
  for (const auto& p : j["teams"][0]["params"]) {
    EXPECT_TRUE(p.contains("note")) << p.dump();
    if (p["field"] == "max_speed") speed = p["written"].get<bool>();
  }
  EXPECT_TRUE(speed);
}

TEST(CliFitPlay, ALogWithoutPossessionsFitsNothingAndSaysSo) {
  TempDir dir;
  LogBuilder b;
  const std::int64_t t0 = 1'700'000'000'000'000'000LL;
  b.record(t0, log::MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i < 120; ++i) {
    b.record(t0 + i * 16'666'667LL, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, i / 60.0, {{0, 0}})));
  }
  const std::string log = b.write(dir.file("empty.log"));
  const std::string part = dir.file("p.pbtxt");
  auto r = run_command(bin() + " fit-play " + shell_quote(log) + " -o " + shell_quote(part));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("yellow: nothing fitted"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("blue: nothing fitted"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("nothing fitted"), std::string::npos) << r.out;
  EXPECT_EQ(read(part).find("_play"), std::string::npos) << read(part);
}

TEST(CliFitPlay, AMissingLogAndAnUnknownTeamAreRefused) {
  auto r = run_command(bin() + " fit-play /nonexistent/x.log");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/x.log"), std::string::npos) << r.err;
  EXPECT_EQ(run_command(bin() + " fit-play " + shell_quote(kSample) + " --team red").exit_code, 2);
}

}  // namespace
}  // namespace skillscope
