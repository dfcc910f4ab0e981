#include "core/world/world_frame.h"

#include <gtest/gtest.h>

namespace skillscope::world {
namespace {

TEST(WorldFrame, LooksUpRobotsByTeamAndId) {
  WorldFrame f;
  for (auto [team, id] :
       {std::pair{TeamColor::kYellow, 0u}, {TeamColor::kYellow, 3u}, {TeamColor::kBlue, 3u}}) {
    RobotState r;
    r.team = team;
    r.id = id;
    f.robots.push_back(r);
  }
  EXPECT_EQ(f.team(TeamColor::kYellow).size(), 2u);
  ASSERT_TRUE(f.robot(TeamColor::kBlue, 3));
  EXPECT_EQ((*f.robot(TeamColor::kBlue, 3))->team, TeamColor::kBlue);
  EXPECT_FALSE(f.robot(TeamColor::kBlue, 0));
}

TEST(FieldGeometry, DefaultsFollowTheRulesOfEachEra) {
  EXPECT_DOUBLE_EQ(FieldGeometry::division_a().length, 12.0);
  EXPECT_DOUBLE_EQ(FieldGeometry::division_b().width, 6.0);
  EXPECT_EQ(FieldGeometry::division_a_2015().defense_shape,
            FieldGeometry::DefenseShape::kQuarterCircles);
}

}  // namespace
}  // namespace skillscope::world
