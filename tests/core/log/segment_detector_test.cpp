#include "core/log/segment_detector.h"

#include <gtest/gtest.h>

#include "core/log/log_format.h"

namespace skillscope::log {
namespace {

constexpr std::int32_t kVision = static_cast<std::int32_t>(MessageType::kVision2014);
constexpr std::int32_t kTrailer = static_cast<std::int32_t>(MessageType::kIndex2021);
Timestamp at_s(double s) { return Timestamp::from_seconds(1000 + s); }

TEST(SegmentDetector, SmallStepBackIsJitterNotASegment) {
  SegmentDetector d;
  EXPECT_FALSE(d.observe(at_s(0), kVision));
  EXPECT_FALSE(d.observe(at_s(10), kVision));
  EXPECT_FALSE(d.observe(at_s(5.5), kVision));  // 4.5 s back
}

TEST(SegmentDetector, StepBackOfMoreThanFiveSecondsStartsASegmentAndGivesTheJump) {
  SegmentDetector d;
  EXPECT_FALSE(d.observe(at_s(10), kVision));
  const auto jump = d.observe(at_s(4), kVision);
  ASSERT_TRUE(jump);
  EXPECT_EQ(*jump, Duration::seconds(-6));
  EXPECT_FALSE(d.observe(at_s(4.5), kVision));  // the new segment's time line
}

TEST(SegmentDetector, IndexTrailerStampedZeroIsLeftOutOfTheTimeLine) {
  SegmentDetector d;
  EXPECT_FALSE(d.observe(at_s(10), kVision));
  EXPECT_FALSE(d.observe(Timestamp::from_ns(0), kTrailer));
  EXPECT_FALSE(d.observe(at_s(11), kVision));
}

TEST(SegmentDetector, RecordAfterARepeatedHeaderStartsASegment) {
  SegmentDetector d;
  EXPECT_FALSE(d.observe(at_s(10), kVision));
  const auto jump = d.observe(at_s(12), kVision, true);
  ASSERT_TRUE(jump);
  EXPECT_EQ(*jump, Duration::seconds(2));
}

}  // namespace
}  // namespace skillscope::log
