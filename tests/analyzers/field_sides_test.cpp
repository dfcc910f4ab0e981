// FieldSides: which goal each team defends, from the referee or from its keeper.
#include "analyzers/field_sides.h"

#include <gtest/gtest.h>

#include "tests/support/frame_builder.h"

namespace skillscope::testing {
namespace {

using analyzers::FieldSides;
using testing::FrameBuilder;
using world::TeamColor;

TEST(FieldSides, RefereeHalfDecidesBothTeamsSides) {
  FieldSides sides;
  sides.update(FrameBuilder().build());  // blue_on_positive_half = true
  EXPECT_EQ(sides.defended_side(TeamColor::kBlue), 1);
  EXPECT_EQ(sides.defended_side(TeamColor::kYellow), -1);
  EXPECT_EQ(sides.attacked_side(TeamColor::kYellow), 1);
  EXPECT_EQ(sides.attacked_side(TeamColor::kBlue), -1);
}

TEST(FieldSides, RefereeHalfIsRememberedWhenLaterMessagesOmitIt) {
  FieldSides sides;
  sides.update(FrameBuilder().build());
  auto f = FrameBuilder().build();
  f.referee.blue_on_positive_half.reset();
  sides.update(f);
  EXPECT_EQ(sides.defended_side(TeamColor::kBlue), 1);
}

TEST(FieldSides, WithoutRefereeHalfAKeeperInItsOuterThirdTellsTheSide) {
  FieldSides sides;
  auto f = FrameBuilder().yellow(0, {-4.2, 0.0}).blue(0, {0.5, 0.0}).build();
  f.referee.blue_on_positive_half.reset();
  f.referee.yellow.goalkeeper = 0;
  f.referee.blue.goalkeeper = 0;
  sides.update(f);
  EXPECT_EQ(sides.defended_side(TeamColor::kYellow), -1);
  // Blue's keeper stands near the centre line: no evidence.
  EXPECT_FALSE(sides.defended_side(TeamColor::kBlue).has_value());
}

TEST(FieldSides, NothingKnownBeforeAnyFrame) {
  FieldSides sides;
  EXPECT_FALSE(sides.defended_side(TeamColor::kYellow).has_value());
  EXPECT_FALSE(sides.attacked_side(TeamColor::kBlue).has_value());
}

}  // namespace
}  // namespace skillscope::testing
