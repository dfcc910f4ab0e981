#include "analyzers/compare/wilson.h"

#include <gtest/gtest.h>

namespace skillscope::analyzers {
namespace {

TEST(WilsonInterval, FourOfSixMatchesTheTextbookValues) {
  const Interval i = wilson_interval(4, 6);
  EXPECT_NEAR(i.lo, 0.2999, 1e-4);
  EXPECT_NEAR(i.hi, 0.9032, 1e-4);
}

TEST(WilsonInterval, HalfOfTenIsSymmetricAboutOneHalf) {
  const Interval i = wilson_interval(5, 10);
  EXPECT_NEAR(i.lo, 0.2366, 1e-4);
  EXPECT_NEAR(i.hi, 0.7634, 1e-4);
}

TEST(WilsonInterval, NoSuccessesStillGivesAnUpperBoundAboveZero) {
  const Interval i = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(i.lo, 0.0);
  EXPECT_NEAR(i.hi, 0.2775, 1e-4);
  const Interval all = wilson_interval(10, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
}

TEST(WilsonInterval, NoTrialsIsTheWholeUnitInterval) {
  const Interval i = wilson_interval(0, 0);
  EXPECT_DOUBLE_EQ(i.lo, 0.0);
  EXPECT_DOUBLE_EQ(i.hi, 1.0);
}

TEST(WilsonInterval, MoreSuccessesThanTrialsIsClampedToAll) {
  const Interval i = wilson_interval(12, 10);
  EXPECT_NEAR(i.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(i.hi, 1.0);
}

}  // namespace
}  // namespace skillscope::analyzers
