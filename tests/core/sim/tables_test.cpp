#include "core/sim/tables.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/skill_actor.h"
#include "core/skills/skills_config.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {

TEST(SimTables, Table3HasThePapersCellsAndRowsBesideItsFigures) {
  auto t = run_table(3, 2, 1, ExperimentParams{});
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  ASSERT_EQ(t->cells.size(), 3u);
  ASSERT_EQ(t->rows.size(), 4u);
  EXPECT_EQ(t->rows[1].paper, (std::vector<int>{84, 48, 85}));
  for (const auto& r : t->rows) {
    ASSERT_EQ(r.successes.size(), 3u);
    for (int s : r.successes) EXPECT_TRUE(s >= 0 && s <= 2);
  }
  // Its Markdown: tests/app/sim_table_format_test.cpp.
}

TEST(SimTables, EveryEpisodeOfACellIsASuccessOrAFailureWithItsCause) {
  auto t = run_table(3, 2, 1, ExperimentParams{});
  ASSERT_TRUE(t.ok()) << t.error().to_string();
  for (const auto& r : t->rows) {
    ASSERT_EQ(r.steals.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(r.successes[i] + r.steals[i] + r.out_of_bounds[i] + r.timeouts[i], 2);
    }
  }
}

TEST(SimTables, OnlyTablesTwoAndThreeExist) {
  EXPECT_FALSE(run_table(4, 1, 1, ExperimentParams{}).ok());
}

TEST(SimApproaches, EverySkillApproachHasAPolicy) {
  for (auto a : {Approach::kAlignNonDribbling, Approach::kDribblingRotate, Approach::kDribblingMove,
                 Approach::kSda, Approach::kKick}) {
    auto p = policy_for(a);
    ASSERT_TRUE(p.ok()) << approach_name(a);
    EXPECT_TRUE((*p)(ExperimentParams{}) != nullptr);
  }
}

// rho at the origin facing +x with the ball on its face, rho2 at (2, 0); T at `taker`.
struct PassScene {
  SimWorld world;
  explicit PassScene(const Eigen::Vector2d& taker) {
    world.add_robot(kRho, {0, 0}, 0);
    world.add_robot(kRho2, {2, 0}, kPi);
    world.add_robot(kTaker, taker, kPi);
    world.place_ball({testing::contact(world.params()), 0});
  }
  RobotCommand act(SkillActor& a, const Eigen::Vector2d& rho_vel = Eigen::Vector2d::Zero()) {
    const world::WorldFrame f = world.frame();
    world::RobotState self = *world.robot(kRho);
    self.vel = rho_vel;
    Random rng(1);
    return a.act({f, self, Eigen::Vector2d(2, 0), 0.0, rng});
  }
};

TEST(SkillApproaches, DribblingAloneDoesNotKickIntoATakerOnTheLaneButAlignNonDribblingDoes) {
  PassScene s({0.35, 0.0});  // T blocks the lane: E(pt) is low
  const auto cfg = skills::SkillsConfig::defaults();
  SkillActor dm(skills::Skill::kDribbleMove, cfg), dr(skills::Skill::kDribbleRotate, cfg),
      anotd(skills::Skill::kAlignNonDribbling, cfg);
  EXPECT_EQ(s.act(dm).label, "DM");
  EXPECT_FALSE(s.act(dm).kick_speed);
  EXPECT_EQ(s.act(dr).label, "DR");
  EXPECT_EQ(s.act(anotd).label, "K");  // the previous team's rule: aligned, so kick
}

TEST(SkillApproaches, KickWaitsWhileTheRobotsSidewaysMotionWouldSendTheBallOffItsAim) {
  PassScene s({-2.0, 1.5});  // T far away: E(pt) is high, rho is aligned
  const auto cfg = skills::SkillsConfig::defaults();
  SkillActor dr(skills::Skill::kDribbleRotate, cfg);
  const RobotCommand still = s.act(dr);
  EXPECT_EQ(still.label, "K");
  EXPECT_TRUE(still.kick_speed);
  // Circling at D_R's s = omega R = 0.38 m/s sideways, a 2.4 m/s pass would leave 9 deg off.
  const RobotCommand circling = s.act(dr, {0, 0.38});
  EXPECT_EQ(circling.label, "K");
  EXPECT_FALSE(circling.kick_speed);
}

// The paper's EXP1 mechanisms against drive-to-ball: D_R stalls pushing against T, which
// takes the ball (steal after 1 s); D_M, from the same start, rotates in place with the
// ball and gets away more often; with T far (860 mm) D_M dribbles round it and passes.
TEST(SkillApproaches, DribblingRotateStallsAgainstADriveToBallTakerWhereDribblingMoveGetsAway) {
  const ExperimentParams p;
  auto dr = policy_for(Approach::kDribblingRotate);
  auto dm = policy_for(Approach::kDribblingMove);
  ASSERT_TRUE(dr.ok() && dm.ok());
  const CellResult stall =
      run_cell(Experiment::kExp1, TakerMode::kDriveToBall, 0.26, 10, 1, *dr, p);
  EXPECT_GE(stall.steals, 9);
  const CellResult away = run_cell(Experiment::kExp1, TakerMode::kDriveToBall, 0.26, 10, 1, *dm, p);
  EXPECT_GT(away.successes, stall.successes + 1);
  const CellResult far = run_cell(Experiment::kExp1, TakerMode::kDriveToBall, 0.86, 10, 1, *dm, p);
  EXPECT_GE(far.successes, 7);
}

// EXP2 against drive-to-ball: D_R orbiting the ball leaves it where T, starting behind rho,
// drives in (stalemate, steal); driving forward round its circle (section 3.3 read
// literally, the dr_forward_circle variant) carries the ball away from T.
// Against a drive-to-ball taker that pushes straight through rho from behind (not the
// default taker, which goes round rho).
TEST(SkillApproaches, ForwardCircleDribblingRotateCarriesTheBallAwayFromATakerPushingFromBehind) {
  ExperimentParams p;
  p.taker.drive_around_robots = false;
  skills::SkillsConfig circle = skills::SkillsConfig::defaults();
  circle.rotate_speed = 1.0;
  auto orbit = policy_for(Approach::kDribblingRotate);
  auto forward = policy_for(Approach::kDribblingRotate, circle);
  ASSERT_TRUE(orbit.ok() && forward.ok());
  const CellResult stuck =
      run_cell(Experiment::kExp2, TakerMode::kDriveToBall, 0.59, 10, 1, *orbit, p);
  const CellResult away =
      run_cell(Experiment::kExp2, TakerMode::kDriveToBall, 0.59, 10, 1, *forward, p);
  EXPECT_GE(stuck.steals, 8);
  EXPECT_GE(away.successes, 7);
}

}  // namespace
}  // namespace skillscope::sim
