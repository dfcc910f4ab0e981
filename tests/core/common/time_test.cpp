// Timestamp and Duration arithmetic on extreme values saturates instead of overflowing.
#include "core/common/time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace skillscope {
namespace {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();

TEST(Timestamp, DifferenceOfExtremeTimesSaturates) {
  const Timestamp early = Timestamp::from_ns(kMin + 5);
  const Timestamp late = Timestamp::from_ns(kMax - 5);
  EXPECT_EQ((late - early).ns(), kMax);
  EXPECT_EQ((early - late).ns(), kMin);
  EXPECT_GT((late - early).to_seconds(), 9.2e9);
}

TEST(Timestamp, AddingBeyondTheRangeSaturates) {
  EXPECT_EQ((Timestamp::from_ns(kMax - 1) + Duration::nanoseconds(10)).ns(), kMax);
  EXPECT_EQ((Timestamp::from_ns(kMin + 1) - Duration::nanoseconds(10)).ns(), kMin);
  Timestamp t = Timestamp::from_ns(kMax);
  t += Duration::seconds(1);
  EXPECT_EQ(t.ns(), kMax);
}

TEST(Timestamp, OrdinaryArithmeticIsExact) {
  const Timestamp t = Timestamp::from_ns(1'700'000'000'000'000'000);
  EXPECT_EQ((t + Duration::milliseconds(3) - t).ns(), 3'000'000);
  EXPECT_EQ((t - Duration::microseconds(7)).ns(), 1'700'000'000'000'000'000 - 7000);
}

TEST(Duration, ExtremeArithmeticSaturates) {
  EXPECT_EQ((Duration::nanoseconds(kMax) + Duration::nanoseconds(1)).ns(), kMax);
  EXPECT_EQ((Duration::nanoseconds(kMin) - Duration::nanoseconds(1)).ns(), kMin);
  EXPECT_EQ((-Duration::nanoseconds(kMin)).ns(), kMax);
  EXPECT_EQ(Duration::microseconds(kMax / 10).ns(), kMax);
  EXPECT_EQ(Duration::milliseconds(kMin / 10).ns(), kMin);
}

TEST(Duration, SecondsOutsideTheRangeSaturateAndNanIsZero) {
  EXPECT_EQ(Duration::seconds(1e300).ns(), kMax);
  EXPECT_EQ(Duration::seconds(-1e300).ns(), kMin);
  EXPECT_EQ(Duration::seconds(std::numeric_limits<double>::infinity()).ns(), kMax);
  EXPECT_EQ(Duration::seconds(std::nan("")).ns(), 0);
  EXPECT_EQ(Duration::seconds(1.5e-9).ns(), 2);
}

}  // namespace
}  // namespace skillscope
