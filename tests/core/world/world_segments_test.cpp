// The world stream over concatenated logs and over well-framed garbage.
#include <gtest/gtest.h>

#include "core/world/world_stream.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/temp_dir.h"

namespace skillscope::world {
namespace {

using testing::LogBuilder;
using testing::TempDir;
constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

LogBuilder two_seconds_of_vision() {
  LogBuilder b;
  b.record(kT0, log::MessageType::kVision2014, testing::make_geometry());
  for (int i = 0; i < 120; ++i) {
    b.record(kT0 + i * 16'666'667LL, log::MessageType::kVision2014,
             testing::make_vision(testing::make_detection_frame(0, i, i / 60.0, {{0, 0}})));
  }
  return b;
}

TEST(WorldSegments, FramesOfAConcatenatedLogCarryTheirSegmentAndTheStartIsReported) {
  TempDir dir;
  const std::string a = two_seconds_of_vision().bytes();
  const auto path = dir.file("twice.log.gz");
  testing::write_file(path, testing::gzip_bytes(a) + testing::gzip_bytes(a));
  std::vector<Error> problems;
  WorldOptions o;
  o.on_problem = [&](const Error& e) { problems.push_back(e); };
  auto s = WorldStream::open(path, o);
  ASSERT_TRUE(s.ok());
  std::uint64_t in_first = 0, in_second = 0;
  s->for_each([&](const WorldFrame& f) { (f.segment == 0 ? in_first : in_second)++; });
  EXPECT_GT(in_first, 100u);
  EXPECT_GT(in_second, 100u);
  EXPECT_EQ(s->stats().segments, 2u);
  int starts = 0;
  for (const auto& p : problems) {
    EXPECT_EQ(p.severity, Severity::kWarning) << p.to_string();
    starts += p.message.find("log segment 2") != std::string::npos;
  }
  EXPECT_EQ(starts, 1);
}

TEST(WorldSegments, WellFramedGarbageIsReportedFewTimesThenSummarised) {
  TempDir dir;
  LogBuilder b;
  for (int i = 0; i < 500; ++i) b.record(kT0 + i * 1'000'000LL, 4, std::string(40, '\xff'));
  std::vector<Error> problems;
  WorldOptions o;
  o.on_problem = [&](const Error& e) { problems.push_back(e); };
  auto s = WorldStream::open(b.write(dir.file("garbage.log")), o);
  ASSERT_TRUE(s.ok());
  s->for_each([](const WorldFrame&) {});
  EXPECT_EQ(s->stats().decode_errors, 500u);
  ASSERT_LE(problems.size(), 12u);
  ASSERT_GE(problems.size(), 2u);
  EXPECT_NE(problems.back().message.find("500 payloads"), std::string::npos)
      << problems.back().message;
  EXPECT_EQ(problems.back().severity, Severity::kError);
  EXPECT_EQ(problems.back().code, ErrorCode::kDamaged);
}

}  // namespace
}  // namespace skillscope::world
