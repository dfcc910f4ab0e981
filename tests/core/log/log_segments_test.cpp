// Concatenated logs (plain or as gzip members) and clocks set back: log segments.
#include <gtest/gtest.h>

#include <limits>

#include "core/log/log_reader.h"
#include "core/log/log_summary.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::log {
namespace {

using testing::LogBuilder;
using testing::TempDir;

constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

LogBuilder one_log() {
  LogBuilder b;
  b.record(kT0, 1, "abc")
      .record(kT0 + 1'000'000, 0, "")
      .record(kT0 + 2'000'000, 1, std::string(100, 'x'));
  return b;
}

struct Read {
  std::vector<RecordView> records;  // payload spans are stale; only the header fields count
  std::optional<Error> problem;
  std::vector<SegmentStart> starts;
};

Read read_all(const std::string& path) {
  Read out;
  auto r = LogReader::open(path);
  EXPECT_TRUE(r.ok());
  if (!r) return out;
  while (auto rec = r->next()) out.records.push_back(*rec);
  out.problem = r->problem();
  out.starts = r->segment_starts();
  return out;
}

TEST(LogSegments, SecondHeaderOfAConcatenatedPlainLogStartsASegment) {
  TempDir dir;
  const std::string a = one_log().bytes();
  const auto path = dir.file("twice.log");
  testing::write_file(path, a + a);
  const Read r = read_all(path);
  EXPECT_FALSE(r.problem.has_value()) << r.problem->to_string();
  ASSERT_EQ(r.records.size(), 6u);
  for (const auto& rec : r.records) EXPECT_NE(rec.type, 1179208773) << "a header read as a record";
  EXPECT_EQ(r.records[2].segment, 0u);
  EXPECT_EQ(r.records[3].segment, 1u);
  EXPECT_EQ(r.records[3].offset, a.size() + kFileHeaderSize);
  ASSERT_EQ(r.starts.size(), 1u);
  EXPECT_TRUE(r.starts[0].repeated_header);
}

TEST(LogSegments, TwoLogsAsGzipMembersAreTwoSegmentsWithEveryRecord) {
  TempDir dir;
  const std::string a = one_log().bytes();
  const auto path = dir.file("twice.log.gz");
  testing::write_file(path, testing::gzip_bytes(a) + testing::gzip_bytes(a));
  const Read r = read_all(path);
  EXPECT_FALSE(r.problem.has_value()) << r.problem->to_string();
  ASSERT_EQ(r.records.size(), 6u);
  EXPECT_EQ(r.records[5].segment, 1u);
  EXPECT_EQ(r.records[5].type, 1);
  EXPECT_EQ(r.records[3].offset, a.size() + kFileHeaderSize);  // offsets in the decompressed stream
}

TEST(LogSegments, SecondHeaderOfAnotherVersionStopsWithAnErrorAtItsOffset) {
  TempDir dir;
  const std::string a = one_log().bytes();
  LogBuilder b(false);
  b.header(kMagic, 7);
  const auto path = dir.file("bad.log");
  testing::write_file(path, a + b.bytes());
  const Read r = read_all(path);
  EXPECT_EQ(r.records.size(), 3u);
  ASSERT_TRUE(r.problem.has_value());
  EXPECT_EQ(r.problem->offset, a.size());
  EXPECT_EQ(r.problem->severity, Severity::kError);
  EXPECT_NE(r.problem->message.find("version 7"), std::string::npos) << r.problem->message;
}

TEST(LogSegments, ReceiveTimeJumpingBackMoreThanFiveSecondsStartsASegment) {
  TempDir dir;
  LogBuilder b;
  b.record(kT0, 4, "a").record(kT0 + 10'000'000'000, 4, "b");
  b.record(kT0 + 6'000'000'000, 4, "reordered");  // 4 s back: same segment
  b.record(kT0 + 1'000'000, 4, "restart");        // 10 s back: a new segment
  const Read r = read_all(b.write(dir.file("jump.log")));
  ASSERT_EQ(r.records.size(), 4u);
  EXPECT_EQ(r.records[2].segment, 0u);
  EXPECT_EQ(r.records[3].segment, 1u);
  ASSERT_EQ(r.starts.size(), 1u);
  EXPECT_FALSE(r.starts[0].repeated_header);
  EXPECT_NEAR(r.starts[0].jump.to_seconds(), -9.999, 1e-6);
}

TEST(LogSegments, SummaryCountsSegmentsAndReportsEachStartAsAWarning) {
  TempDir dir;
  const std::string a = one_log().bytes();
  const auto path = dir.file("thrice.log.gz");
  testing::write_file(path,
                      testing::gzip_bytes(a) + testing::gzip_bytes(a) + testing::gzip_bytes(a));
  auto s = summarize_log(path);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->records, 9u);
  EXPECT_EQ(s->segments, 3u);
  EXPECT_TRUE(s->clean());
  int warnings = 0;
  for (const auto& p : s->problems) warnings += p.message.find("log segment") != std::string::npos;
  EXPECT_EQ(warnings, 2);
  EXPECT_EQ(s->records_by_type.count(1179208773), 0u);
}

TEST(LogSegments, CameraRatesAreTakenWithinSegments) {
  TempDir dir;
  LogBuilder b;
  for (int i = 0; i <= 60; ++i) {
    b.record(kT0 + i * 16'666'667LL, MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, 5.0 + i / 60.0)));
  }
  const std::string once = b.bytes();
  const auto path = dir.file("twice.log");
  testing::write_file(path, once + once);
  auto s = summarize_log(path);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->segments, 2u);
  EXPECT_EQ(s->cameras.at(0).frames, 122u);
  EXPECT_NEAR(s->cameras.at(0).frame_rate(), 60.0, 1e-6);
}

TEST(LogSegments, ExtremeTimestampsGiveASaturatedNotANegativeDuration) {
  TempDir dir;
  LogBuilder b;
  b.record(std::numeric_limits<std::int64_t>::min() + 1, 4, "")
      .record(std::numeric_limits<std::int64_t>::max(), 4, "");
  auto s = summarize_log(b.write(dir.file("extreme.log")));
  ASSERT_TRUE(s.ok());
  EXPECT_GT(s->duration().to_seconds(), 9.2e9);
}

}  // namespace
}  // namespace skillscope::log
