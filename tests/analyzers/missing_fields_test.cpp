// A real log may leave out optional fields. The sample log rewritten without any robot
// orientation (as some official logs are) keeps "unknown" unknown in the fused world and
// still yields its kicks and passes: a kick is a ball leaving a robot's reach fast,
// whatever the robot's heading; the SDA's eq. (1) says when it estimated a heading.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "analyzers/log_analysis.h"
#include "core/common/angles.h"
#include "core/log/log_format.h"
#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/skills/alignment.h"
#include "core/world/world_stream.h"
#include "ssl_vision_wrapper.pb.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers {
namespace {

const std::string kSample = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";

// `in` written again with every robot detection's orientation cleared.
void write_without_orientation(const std::string& in, const std::string& out) {
  auto reader = log::LogReader::open(in);
  ASSERT_TRUE(reader.ok()) << reader.error().to_string();
  auto writer = log::LogWriter::create(out, log::Compression::kNone);
  ASSERT_TRUE(writer.ok()) << writer.error().to_string();
  while (auto rec = reader->next()) {
    if (rec->type != static_cast<std::int32_t>(log::MessageType::kVision2014)) {
      ASSERT_TRUE(writer->write(*rec).ok());
      continue;
    }
    SSL_WrapperPacket w;
    ASSERT_TRUE(w.ParseFromArray(rec->payload.data(), static_cast<int>(rec->payload.size())));
    if (w.has_detection()) {
      for (auto& r : *w.mutable_detection()->mutable_robots_yellow()) r.clear_orientation();
      for (auto& r : *w.mutable_detection()->mutable_robots_blue()) r.clear_orientation();
    }
    const std::string bytes = w.SerializeAsString();
    ASSERT_TRUE(writer
                    ->write(rec->timestamp, rec->type,
                            {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()})
                    .ok());
  }
  ASSERT_TRUE(writer->close().ok());
}

TEST(MissingFields, RobotsWithoutOrientationKeepAnUnknownHeadingInTheFusedWorld) {
  testing::TempDir dir;
  const std::string stripped = dir.file("no_orientation.log");
  write_without_orientation(kSample, stripped);
  auto stream = world::WorldStream::open(stripped, world::WorldOptions{});
  ASSERT_TRUE(stream.ok());
  int robots = 0;
  while (auto f = stream->next()) {
    for (const auto& r : f->robots) {
      EXPECT_FALSE(r.heading_known);
      EXPECT_EQ(r.heading, 0.0);  // nothing invented
      ++robots;
    }
  }
  EXPECT_GT(robots, 1000);
}

TEST(MissingFields, KicksAndPassesAreFoundWithoutAnyOrientation) {
  testing::TempDir dir;
  std::size_t kicks = 0, matched = 0, passes_with = 0, passes_without = 0;
  for (const char* name : {"match_seed1", "match_seed2", "match_seed21"}) {
    const std::string log = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/" + name + ".log.gz";
    const std::string stripped = dir.file(std::string(name) + ".log");
    write_without_orientation(log, stripped);
    LogAnalysisOptions o;
    auto with = analyze_log(log, o);
    auto without = analyze_log(stripped, o);
    ASSERT_TRUE(with.ok() && without.ok());
    const auto& a = with->result;
    const auto& b = without->result;
    kicks += a.kicks.size();
    // The kicks found with orientation are found without it (a few more may be: the ball
    // no longer has to leave ahead of the robot's face).
    for (const auto& k : a.kicks) {
      for (const auto& m : b.kicks) {
        if (m.kicker == k.kicker && std::abs((m.time - k.time).to_seconds()) < 0.1) {
          ++matched;
          break;
        }
      }
    }
    passes_with += a.passes.size();
    passes_without += b.passes.size();
  }
  ASSERT_GT(kicks, 20u);
  EXPECT_GE(static_cast<double>(matched), 0.9 * static_cast<double>(kicks))
      << matched << " of " << kicks;
  EXPECT_GE(static_cast<double>(passes_without), 0.8 * static_cast<double>(passes_with))
      << passes_without << " passes without orientation, " << passes_with << " with";
  std::printf("without orientation: %zu of %zu kicks found again, %zu passes (%zu with)\n", matched,
              kicks, passes_without, passes_with);
}

TEST(MissingFields, TheSdaEstimatesAnUnknownHeadingFromMotionThenTheBall) {
  world::RobotState r;
  r.pos = {0, 0};
  r.heading_known = false;
  r.vel = {0, 1.0};  // moving: its direction of motion
  EXPECT_NEAR(skills::estimated_heading(r, {1, 0}), kPi / 2, 1e-12);
  r.vel = {0.05, 0};  // nearly still: toward the ball
  EXPECT_NEAR(skills::estimated_heading(r, {0, -1}), -kPi / 2, 1e-12);
  auto cfg = skills::SkillsConfig::defaults();
  const auto a = skills::alignment(r, {0, -0.1}, {0, -3}, cfg);
  EXPECT_TRUE(a.heading_estimated);
  EXPECT_TRUE(a.aligned);  // faces the ball, the ball within d, the target beyond it
  r.heading_known = true;
  r.heading = 0;
  EXPECT_FALSE(skills::alignment(r, {0, -0.1}, {0, -3}, cfg).heading_estimated);
}

}  // namespace
}  // namespace skillscope::analyzers
