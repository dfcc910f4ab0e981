// Passing-with-marking episodes: layouts, the judge, determinism, the baseline policy.
#include <gtest/gtest.h>

#include "core/sim/episode_runner.h"
#include "core/sim/kick_policy.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {
using namespace testing;

PolicyFactory kick_factory() {
  return [](const ExperimentParams& p) { return std::make_unique<KickPolicy>(p.sim); };
}

TEST(StartLayout, Exp1PutsRhoFacingTheBallAndTBetweenBallAndRho2) {
  ExperimentParams p;
  p.position_jitter = 0;
  p.heading_jitter = 0;
  p.teammate_jitter = 0;
  const StartLayout s = start_layout({Experiment::kExp1, TakerMode::kDriveToBall, 0.36, 1, 0}, p);
  EXPECT_NEAR((s.taker - s.ball).norm(), 0.36, 1e-12);
  EXPECT_NEAR(s.rho_heading, 0.0, 1e-12);  // toward the ball and T
  EXPECT_LT(s.rho.x(), s.ball.x());
  EXPECT_LT(s.taker.x(), s.rho2.x());
  EXPECT_NEAR(s.taker.y(), s.rho2.y(), 1e-12);  // T blocks the first pass
}

TEST(StartLayout, Exp2PutsTheBallOnRhosDribblerFacingAwayFromT) {
  ExperimentParams p;
  p.position_jitter = 0;
  p.heading_jitter = 0;
  const StartLayout s = start_layout({Experiment::kExp2, TakerMode::kClearBall, 0.59, 1, 0}, p);
  EXPECT_NEAR((s.taker - s.ball).norm(), 0.59, 1e-12);
  EXPECT_NEAR(std::abs(s.rho_heading), kPi, 1e-12);
  EXPECT_GT(s.taker.x(), s.rho.x());  // T behind rho
  EXPECT_NEAR((s.rho - s.ball).norm(), contact(p.sim) + p.rho_gap_exp2, 1e-12);
}

TEST(StartLayout, EpisodesArePerturbedDifferentlyButReproducibly) {
  const ExperimentParams p;
  const EpisodeSpec a{Experiment::kExp1, TakerMode::kDriveToBall, 0.26, 5, 0};
  EpisodeSpec b = a;
  b.episode = 1;
  EXPECT_EQ(start_layout(a, p).rho, start_layout(a, p).rho);
  EXPECT_NE(start_layout(a, p).rho, start_layout(b, p).rho);
  EXPECT_LE((start_layout(b, p).ball - p.ball_start).cwiseAbs().maxCoeff(), p.position_jitter);
}

TEST(EpisodeRunner, SameSpecGivesTheSameEpisodeBitForBit) {
  const ExperimentParams p;
  const EpisodeSpec spec{Experiment::kExp1, TakerMode::kClearBall, 0.26, 3, 4};
  KickPolicy k1(p.sim), k2(p.sim);
  const EpisodeResult a = run_episode(spec, k1, p), b = run_episode(spec, k2, p);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.duration, b.duration);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].time, b.events[i].time);
    EXPECT_EQ(a.events[i].speed, b.events[i].speed);
  }
}

TEST(EpisodeRunner, KickPolicyPassesWhenTheTakerStartsFarBehind) {
  const ExperimentParams p;
  const CellResult cell =
      run_cell(Experiment::kExp1, TakerMode::kDriveToBall, -2.5, 10, 1, kick_factory(), p);
  EXPECT_GE(cell.successes, 9);
  for (const auto& r : cell.results) {
    if (r.outcome == Outcome::kSuccess) {
      EXPECT_TRUE(r.pass_time.has_value());
    }
  }
}

TEST(EpisodeRunner, ClearBallTakerBeatsTheNaiveKickInExp2) {
  const ExperimentParams p;
  const CellResult cell =
      run_cell(Experiment::kExp2, TakerMode::kClearBall, 0.59, 10, 1, kick_factory(), p);
  EXPECT_EQ(cell.successes + cell.steals + cell.out_of_bounds + cell.timeouts, 10);
  EXPECT_GE(cell.out_of_bounds, 5);
}

// A passer that stands still: drive-to-ball takes the ball from it (steal after 1 s).
class StandStill : public Actor {
 public:
  RobotCommand act(const ActorContext& ctx) override {
    RobotCommand c;
    c.target_pos = ctx.self.pos;
    c.target_heading = ctx.self.heading;
    return c;
  }
  std::string_view name() const override { return "stand_still"; }
};

TEST(EpisodeJudge, DriveToBallStealsFromAPasserThatDoesNothing) {
  const ExperimentParams p;
  StandStill idle;
  const EpisodeResult r =
      run_episode({Experiment::kExp1, TakerMode::kDriveToBall, 0.46, 1, 0}, idle, p);
  EXPECT_EQ(r.outcome, Outcome::kSteal);
  EXPECT_GE(r.duration, p.judge.steal_time);
}

TEST(EpisodeJudge, NothingHappeningEndsInATimeout) {
  ExperimentParams p;
  p.timeout = 2.0;
  StandStill idle;
  // T far away behind rho, drive-to-ball: it cannot reach the ball through rho in 2 s.
  const EpisodeResult r =
      run_episode({Experiment::kExp1, TakerMode::kDriveToBall, -4.0, 1, 0}, idle, p);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_NEAR(r.duration, 2.0, 1e-9);
}

}  // namespace
}  // namespace skillscope::sim
