// Counterfactual rollouts from a given world frame: the start, the judge's ends, pairing and
// determinism across threads, and the sign of a large true difference.
#include <gtest/gtest.h>

#include "core/sim/episode_runner.h"
#include "core/sim/rollout/rollout.h"
#include "core/sim/rollout/rollout_batch.h"
#include "core/sim/skill_actor.h"

namespace skillscope::sim {
namespace {

world::RobotState robot(world::TeamColor team, std::uint32_t id, Eigen::Vector2d pos,
                        double heading, Eigen::Vector2d vel = Eigen::Vector2d::Zero()) {
  world::RobotState r;
  r.team = team;
  r.id = id;
  r.pos = pos;
  r.heading = heading;
  r.vel = vel;
  return r;
}

// EXP1 as a logged frame: blue 0 faces the ball, the yellow taker 0.26 m beyond it blocks
// the lane to blue 1 (the paper's Fig. 8), on the 9 x 6 m field.
RolloutStart exp1_frame() {
  RolloutStart s;
  const ExperimentParams p;
  const Eigen::Vector2d ball = p.ball_start;
  s.frame.ball = world::BallState{};
  s.frame.ball->pos = ball;
  s.frame.robots = {
      robot(world::TeamColor::kYellow, 0, ball + Eigen::Vector2d(0.26, 0), kPi),
      robot(world::TeamColor::kBlue, 0, ball - Eigen::Vector2d(p.rho_distance_exp1, 0), 0),
      robot(world::TeamColor::kBlue, 1,
            {p.teammate.area_min.x(), 0.5 * (p.teammate.area_min.y() + p.teammate.area_max.y())},
            kPi)};
  std::sort(s.frame.robots.begin(), s.frame.robots.end(), [](const auto& a, const auto& b) {
    return std::pair(a.team, a.id) < std::pair(b.team, b.id);
  });
  s.carrier = {world::TeamColor::kBlue, 0};
  return s;
}

RolloutParams one_presser(RolloutOpponent o) {
  RolloutParams p;
  p.pressers = 1;
  p.opponent = o;
  p.horizon = 4;
  return p;
}

skills::SkillsConfig kick_only() {
  skills::SkillsConfig c = skills::SkillsConfig::defaults();
  c.kick_only = true;
  return c;
}

int successes(const std::vector<RolloutResult>& r) {
  int n = 0;
  for (const auto& x : r) n += world::rollout_success(x.end);
  return n;
}

TEST(Rollout, NeedsABallAndTheCarrierInTheFrame) {
  RolloutStart s = exp1_frame();
  EXPECT_TRUE(can_roll_out(s));
  s.carrier = {world::TeamColor::kBlue, 5};
  EXPECT_FALSE(can_roll_out(s));
  s = exp1_frame();
  s.frame.ball.reset();
  EXPECT_FALSE(can_roll_out(s));
}

TEST(Rollout, ABallRollingOffTheFieldEndsOut) {
  RolloutStart s = exp1_frame();
  s.frame.ball->pos = {4.3, 2.8};
  s.frame.ball->vel = {3.0, 0.0};
  const RolloutResult r =
      run_rollout(s, skills::SkillsConfig::defaults(), one_presser(RolloutOpponent::kDrive), 1, 0);
  EXPECT_EQ(r.end, world::RolloutEnd::kOut);
  EXPECT_LT(r.duration, 1.0);
}

TEST(Rollout, NothingHappeningUntilTheHorizonIsATimeoutOrKept) {
  RolloutStart s = exp1_frame();
  s.frame.robots.erase(s.frame.robots.begin() + 2);  // no opponent
  s.frame.ball->pos = {-4.0, -2.5};                  // far from everyone
  RolloutParams p = one_presser(RolloutOpponent::kDrive);
  p.horizon = 0.2;
  const RolloutResult r = run_rollout(s, skills::SkillsConfig::defaults(), p, 1, 0);
  EXPECT_EQ(r.end, world::RolloutEnd::kTimeout);
  EXPECT_NEAR(r.duration, 0.2, 0.011);
}

TEST(Rollout, SameSeedAndIndexGiveTheSameRolloutAndOtherIndicesDiffer) {
  const RolloutStart s = exp1_frame();
  const RolloutParams p = one_presser(RolloutOpponent::kMix);
  const auto a = run_rollout(s, skills::SkillsConfig::defaults(), p, 3, 2);
  const auto b = run_rollout(s, skills::SkillsConfig::defaults(), p, 3, 2);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.physics_steps, b.physics_steps);
  bool differs = false;  // the start's jitter and the skills' draws follow the index
  for (std::uint64_t i = 0; i < 5; ++i) {
    if (i != 2)
      differs |= run_rollout(s, skills::SkillsConfig::defaults(), p, 3, i).duration != a.duration;
  }
  EXPECT_TRUE(differs);
}

TEST(RolloutBatch, ResultsAreTheSameForAnyNumberOfThreads) {
  RolloutBatch b;
  b.starts = {exp1_frame(), exp1_frame()};
  b.starts[1].frame.ball.reset();  // cannot be rolled out: no results
  b.variants = {skills::SkillsConfig::defaults(), kick_only()};
  b.rollouts = 3;
  b.params = one_presser(RolloutOpponent::kMix);
  b.params.horizon = 1.5;
  const auto one = run_rollouts(b, 1), two = run_rollouts(b, 2);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_TRUE(one[1].empty());
  ASSERT_EQ(one[0].size(), 2u);
  for (std::size_t v = 0; v < 2; ++v) {
    ASSERT_EQ(one[0][v].size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(one[0][v][k].end, two[0][v][k].end);
      EXPECT_EQ(one[0][v][k].duration, two[0][v][k].duration);
    }
  }
}

// The pair with a large true difference: the SDA against K-only in EXP1 with a clear-ball
// taker at 0.26 m blocking the lane. The truth: 20 EXP1 episodes (generated, jittered
// starts, the experiment's own judge, 15 s) per config, the carrier on the planner's
// targets as in the rollouts; the rollouts start from one frame of that layout.
TEST(Rollout, GetsTheSignOfALargeTrueDifferenceRight) {
  const ExperimentParams ep;
  auto truth = [&](const skills::SkillsConfig& cfg) {
    const PolicyFactory f = [cfg](const ExperimentParams&) {
      return std::make_unique<SkillActor>(std::nullopt, cfg, SkillActor::TargetSource::kPlanner);
    };
    return run_cell(Experiment::kExp1, TakerMode::kClearBall, 0.26, 20, 7, f, ep).successes;
  };
  const int true_sda = truth(skills::SkillsConfig::defaults()), true_k = truth(kick_only());
  RolloutBatch b;
  b.starts = {exp1_frame()};
  b.variants = {skills::SkillsConfig::defaults(), kick_only()};
  b.rollouts = 20;
  b.params = one_presser(RolloutOpponent::kClear);
  const auto r = run_rollouts(b, 2);
  const int sda = successes(r[0][0]), k = successes(r[0][1]);
  ASSERT_GE(std::abs(true_sda - true_k), 6) << true_sda << " vs " << true_k;  // large
  EXPECT_EQ(sda > k, true_sda > true_k) << "rollouts " << sda << " vs " << k;
  EXPECT_NE(sda, k);
}

}  // namespace
}  // namespace skillscope::sim
