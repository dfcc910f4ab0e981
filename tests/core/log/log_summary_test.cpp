#include "core/log/log_summary.h"

#include <gtest/gtest.h>

#include "core/log/log_index.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;
using testing::TempDir;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

LogBuilder match() {
  LogBuilder b;
  b.record(kT0, MessageType::kVision2014, testing::make_geometry(12000, 9000, 1800));
  b.record(kT0, MessageType::kRefbox2013,
           testing::make_referee(1, Referee::NORMAL_FIRST_HALF_PRE, Referee::HALT, 0, "TIGERs",
                                 "ER-Force"));
  // Two cameras, 60 Hz and 75 Hz, for 2 s.
  for (int i = 0; i <= 120; ++i)
    b.record(kT0 + i * 16'666'667, MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, 10.0 + i / 60.0)));
  for (int i = 0; i <= 150; ++i)
    b.record(kT0 + i * 13'333'333, MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(3, i, 10.0 + i / 75.0)));
  b.record(kT0 + 500'000'000, MessageType::kRefbox2013,
           testing::make_referee(2, Referee::NORMAL_FIRST_HALF, Referee::NORMAL_START, 1, "TIGERs",
                                 "ER-Force"));
  b.record(kT0 + 600'000'000, MessageType::kRefbox2013,
           testing::make_referee(3, Referee::NORMAL_FIRST_HALF, Referee::NORMAL_START, 1, "TIGERs",
                                 "ER-Force"));
  b.record(kT0 + 1'000'000'000, MessageType::kRefbox2013,
           testing::make_referee(4, Referee::NORMAL_FIRST_HALF, Referee::STOP, 2, "TIGERs",
                                 "ER-Force", 1, 0));
  b.record(kT0 + 1'100'000'000, MessageType::kVisionTracker2020,
           testing::make_tracker("abc", "TIGERs AutoRef", 1, 1.0));
  b.record(kT0 + 1'200'000'000, MessageType::kVisionTracker2020,
           testing::make_tracker("abc", "TIGERs AutoRef", 2, 1.1));
  b.record(kT0 + 1'300'000'000, MessageType::kVisionTracker2020,
           testing::make_tracker("def", "ER-Force AutoRef", 1, 1.2));
  b.record(kT0 + 2'000'000'000, MessageType::kVision2014, testing::make_geometry(9000, 6000, 1000));
  return b;
}

TEST(LogSummary, ReportsCountsTimeSpanCamerasFieldTeamsScoreAndTrackers) {
  TempDir dir;
  auto s = summarize_log(match().write(dir.file("m.log")));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->version, 1);
  EXPECT_EQ(s->compression, Compression::kNone);
  EXPECT_EQ(s->records, 2u + 121 + 151 + 3 + 3 + 1);
  EXPECT_EQ(s->records_by_type.at(4), 2u + 121 + 151);
  EXPECT_EQ(s->records_by_type.at(3), 4u);
  EXPECT_EQ(s->records_by_type.at(5), 3u);
  EXPECT_EQ(s->duration().ns(), 120 * 16'666'667);  // camera 0's last frame
  ASSERT_EQ(s->cameras.size(), 2u);
  EXPECT_NEAR(s->cameras.at(0).frame_rate(), 60.0, 1e-6);
  EXPECT_NEAR(s->cameras.at(3).frame_rate(), 75.0, 1e-6);
  ASSERT_TRUE(s->field);
  EXPECT_DOUBLE_EQ(s->field->length_m, 9.0);  // the last geometry packet wins
  EXPECT_DOUBLE_EQ(s->field->goal_width_m, 1.0);
  EXPECT_EQ(*s->yellow_name, "TIGERs");
  EXPECT_EQ(*s->blue_name, "ER-Force");
  EXPECT_EQ(*s->yellow_score, 1u);
  EXPECT_EQ(*s->blue_score, 0u);
  EXPECT_EQ(s->stages, (std::vector<std::string>{"NORMAL_FIRST_HALF_PRE", "NORMAL_FIRST_HALF"}));
  EXPECT_EQ(s->commands.at("NORMAL_START"), 1u);  // repeated messages of one command count once
  EXPECT_EQ(s->commands.at("STOP"), 1u);
  EXPECT_EQ(s->commands.at("HALT"), 1u);
  ASSERT_EQ(s->trackers.size(), 2u);
  EXPECT_EQ(s->trackers[0].uuid, "abc");
  EXPECT_EQ(s->trackers[0].frames, 2u);
  EXPECT_EQ(s->trackers[1].source_name, "ER-Force AutoRef");
  EXPECT_FALSE(s->has_index);
  EXPECT_TRUE(s->clean());
}

TEST(LogSummary, SeesTheIndexTrailerAndLeavesItOutOfTheTimeSpan) {
  TempDir dir;
  const auto in = match().write(dir.file("m.log"));
  ASSERT_TRUE(write_indexed_copy(in, dir.file("i.log")).ok());
  auto s = summarize_log(dir.file("i.log"));
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s->has_index);
  EXPECT_EQ(s->first->ns(), kT0);
  EXPECT_EQ(s->records_by_type.at(6), 1u);
}

TEST(LogSummary, LegacyVisionGivesCamerasAndLegacyField) {
  TempDir dir;
  LogBuilder b;
  b.record(kT0, MessageType::kVision2010, testing::make_legacy_geometry(6050, 4050));
  for (int i = 0; i < 10; ++i)
    b.record(kT0 + i, MessageType::kVision2010,
             testing::make_legacy_vision(testing::make_detection_frame(1, i, i / 60.0)));
  auto s = summarize_log(b.write(dir.file("l.log")));
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s->field);
  EXPECT_TRUE(s->field->legacy);
  EXPECT_DOUBLE_EQ(s->field->length_m, 6.05);
  EXPECT_NEAR(s->cameras.at(1).frame_rate(), 60.0, 1e-6);
}

TEST(LogSummary, KeepsWhatWasReadBeforeAFaultAndReportsIt) {
  TempDir dir;
  LogBuilder b = match();
  b.record(kT0 + 3'000'000'000, 4, "\xff\xff not protobuf");
  b.record_header(kT0 + 4'000'000'000, 4, -1);
  std::vector<Error> seen;
  auto s = summarize_log(b.write(dir.file("bad.log")), [&](const Error& e) { seen.push_back(e); });
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->decode_errors, 1u);
  EXPECT_EQ(s->cameras.size(), 2u);
  EXPECT_EQ(*s->yellow_name, "TIGERs");
  ASSERT_EQ(s->problems.size(), 2u);
  EXPECT_EQ(seen.size(), 2u);
  EXPECT_FALSE(s->clean());
}

TEST(LogSummary, TruncatedLastRecordIsOnlyAWarning) {
  TempDir dir;
  LogBuilder b = match();
  b.record_header(kT0 + 4'000'000'000, 4, 50).raw("cut");
  auto s = summarize_log(b.write(dir.file("t.log")));
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s->problems.size(), 1u);
  EXPECT_EQ(s->problems[0].severity, Severity::kWarning);
  EXPECT_TRUE(s->clean());
}

}  // namespace
}  // namespace skillscope::log
