#include "core/common/angles.h"
#include "analyzers/match_analyzer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/scripted_scene.h"

namespace skillscope::analyzers {
namespace {

using testing::ScriptedScene;
using world::TeamColor;

AnalysisResult analyze(const std::vector<world::WorldFrame>& frames, EpisodeEvaluator ev = {}) {
  MatchAnalyzer m{default_analyzer_config(), std::move(ev)};
  for (const auto& f : frames) m.on_frame(f);
  m.finish();
  return m.result();
}

// The same with the hand rules alone (analyzers.observed.use_model false). The model was
// trained on matches, where opponents are always near; a scene with no opponent within
// 3 m lies outside what it saw (docs/analyzers.md, "The model": it calls such a rotation
// D_M), so the scenes that check the rules run without it.
AnalysisResult analyze_by_rules(const std::vector<world::WorldFrame>& frames) {
  AnalyzerConfig cfg = default_analyzer_config();
  cfg.observed.use_model = false;
  MatchAnalyzer m{cfg, {}};
  for (const auto& f : frames) m.on_frame(f);
  m.finish();
  return m.result();
}

TEST(MatchAnalyzer, PassToATeammateIsCompletedAndNamesTheReceiver) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.add(TeamColor::kYellow, 3, {1, 2}, 0);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.1, frames);  // the kick comes almost at once: observed K
  s.kick(3.0);
  s.run(2.0, frames);
  auto r = analyze(frames);
  ASSERT_EQ(r.kicks.size(), 1u);
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kCompleted);
  ASSERT_TRUE(r.passes[0].receiver);
  EXPECT_EQ(r.passes[0].receiver->id, 2u);
  EXPECT_NEAR(r.passes[0].length, 1.8, 0.1);
  EXPECT_FALSE(r.passes[0].shot);
}

TEST(MatchAnalyzer, OpponentOnTheLaneInterceptsThePass) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kBlue, 2, {3, 0}, kPi);
  s.add(TeamColor::kYellow, 5, {1.5, 0}, kPi);
  s.set_catcher(TeamColor::kYellow, 5, true);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.kick(3.0);
  s.run(2.0, frames);
  auto r = analyze(frames);
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kIntercepted);
  EXPECT_EQ(r.passes[0].receiver->team, TeamColor::kYellow);
  ASSERT_FALSE(r.possession_changes.empty());
  EXPECT_EQ(*r.possession_changes.back().to, TeamColor::kYellow);
  EXPECT_TRUE(r.steals.empty());  // an interception is no steal
}

TEST(MatchAnalyzer, OpponentPressingTheKickerDoesNotReceiveTheBallAtTheContact) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.add(TeamColor::kYellow, 5, {0.12, 0.14}, -kPi / 2);  // beside the ball on the dribbler
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze(frames);
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kCompleted);
  ASSERT_TRUE(r.passes[0].receiver);
  EXPECT_EQ(r.passes[0].receiver->id, 2u);
}

TEST(MatchAnalyzer, BallOverTheTouchLineIsOut) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 2}, kPi / 2);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze(frames);
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kOutTouchLine);
}

TEST(MatchAnalyzer, ShotIntoTheGoalIsAGoalConfirmedByTheScore) {
  ScriptedScene s;
  // Blue defends negative x (blue_on_positive_half = false), so it attacks +x.
  s.add(TeamColor::kBlue, 3, {3.5, 0.1}, 0);
  s.attach(TeamColor::kBlue, 3);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.kick(4.0);
  s.run(0.6, frames, [](ScriptedScene&, double) {});
  s.frame().referee.blue.score = 1;
  s.run(1.0, frames);
  auto r = analyze(frames);
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_TRUE(r.passes[0].shot);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kGoal);
  EXPECT_TRUE(r.passes[0].goal_confirmed);
}

TEST(MatchAnalyzer, KickTowardOwnGoalIsNotAShot) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 3, {-2.0, 0.0}, kPi);
  s.attach(TeamColor::kBlue, 3);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.kick(2.0);
  s.run(0.5, frames);
  auto r = analyze(frames);
  ASSERT_EQ(r.kicks.size(), 1u);
  s.run(2.0, frames);
  r = analyze(frames);
  ASSERT_FALSE(r.passes.empty());
  EXPECT_FALSE(r.passes[0].shot);
}

TEST(MatchAnalyzer, BallIntoTheKickersOwnGoalIsAnOwnGoalConfirmedByTheOtherScore) {
  ScriptedScene s;
  // Blue defends negative x; its robot kicks toward that goal.
  s.add(TeamColor::kBlue, 3, {-3.5, 0.1}, kPi);
  s.attach(TeamColor::kBlue, 3);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.kick(4.0);
  s.run(0.6, frames);
  s.frame().referee.yellow.score = 1;
  s.run(1.0, frames);
  auto r = analyze(frames);
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_FALSE(r.passes[0].shot);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kOwnGoal);
  EXPECT_TRUE(r.passes[0].goal_confirmed);
}

TEST(MatchAnalyzer, FramesOutsideRunningPlayAreNotAnalysed) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.attach(TeamColor::kBlue, 1);
  s.frame().referee.running = false;
  s.frame().referee.command = world::Command::kStop;
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.kick(3.0);
  s.run(1.0, frames);
  auto r = analyze(frames);
  EXPECT_TRUE(r.kicks.empty());
  EXPECT_EQ(r.running_frames, 0u);
}

TEST(MatchAnalyzer, QuickKickAfterReceivingIsObservedK) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.1, frames);
  s.kick(3.0);
  s.run(1.0, frames);
  auto r = analyze(frames);
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_EQ(r.episodes[0].robot.id, 1u);
  EXPECT_EQ(r.episodes[0].end_reason, EpisodeEnd::kKicked);
  EXPECT_EQ(r.episodes[0].observed, ObservedSkill::kKick);
  ASSERT_TRUE(r.episodes[0].pass_index);
  EXPECT_EQ(r.passes.at(*r.episodes[0].pass_index).outcome, PassOutcome::kCompleted);
}

TEST(MatchAnalyzer, AnEpisodesPassIndexPointsAtThePassItsKickMadeWhichTheEvaluatorIsGiven) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.1, frames);
  s.kick(3.0);
  s.run(1.5, frames);  // blue 2 receives and holds the ball
  s.set_catcher(TeamColor::kBlue, 1, true);
  s.kick(3.0);  // and passes it back
  s.run(1.5, frames);
  std::vector<std::pair<RobotId, Timestamp>> evaluated;  // the evaluator's pass, per episode
  auto r = analyze(frames, [&](const world::WorldFrame&, const PassEvent* p, PossessionEpisode& e) {
    if (p) evaluated.emplace_back(e.robot, p->kick.time);
  });
  ASSERT_EQ(r.passes.size(), 2u);
  int with_pass = 0;
  for (const auto& e : r.episodes) {
    if (!e.pass_index) continue;
    ++with_pass;
    ASSERT_LT(*e.pass_index, r.passes.size());
    const PassEvent& p = r.passes[*e.pass_index];
    EXPECT_EQ(p.kick.kicker, e.robot);
    EXPECT_LE(p.kick.time, e.end);
    EXPECT_NE(std::find(evaluated.begin(), evaluated.end(), std::pair{e.robot, p.kick.time}),
              evaluated.end());
  }
  EXPECT_EQ(with_pass, 2);
  EXPECT_EQ(evaluated.size(), 2u);
}

TEST(MatchAnalyzer, DribblingAMetreThenPassingIsObservedDM) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {-1, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  s.robot(TeamColor::kBlue, 1).vel = {0.8, 0};
  std::vector<world::WorldFrame> frames;
  s.run(1.25, frames);
  s.robot(TeamColor::kBlue, 1).vel = {0, 0};
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze(frames);
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_EQ(r.episodes[0].observed, ObservedSkill::kDribblingMove);
  EXPECT_NEAR(r.episodes[0].ball_displacement, 1.0, 0.05);
}

TEST(MatchAnalyzer, RotatingWithTheBallInPlaceThenPassingIsObservedDR) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, kPi / 2);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  s.robot(TeamColor::kBlue, 1).omega = -kPi / 2;  // a quarter turn in a second, toward robot 2
  std::vector<world::WorldFrame> frames;
  s.run(1.0, frames);
  s.robot(TeamColor::kBlue, 1).omega = 0;
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze_by_rules(frames);
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_EQ(r.episodes[0].observed, ObservedSkill::kDribblingRotate);
  EXPECT_GT(r.episodes[0].heading_change, 1.0);
}

TEST(MatchAnalyzer, RotatingWithTheBallWhileAnOpponentShovesThePairIsObservedDR) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, kPi / 2);
  s.add(TeamColor::kBlue, 2, {2, 1.5}, kPi);
  s.add(TeamColor::kYellow, 7, {-0.19, 0}, 0);  // in contact with the holder's side
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  s.robot(TeamColor::kBlue, 1).omega = -kPi / 2;
  s.robot(TeamColor::kBlue, 1).vel = {0.6, 0};  // shoved along: 0.6 m in the second
  s.robot(TeamColor::kYellow, 7).vel = {0.6, 0};
  std::vector<world::WorldFrame> frames;
  s.run(1.0, frames);
  s.robot(TeamColor::kBlue, 1).omega = 0;
  s.robot(TeamColor::kBlue, 1).vel = {0, 0};
  s.robot(TeamColor::kYellow, 7).vel = {0, 0};
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze(frames);
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_EQ(r.episodes[0].robot.id, 1u);
  EXPECT_EQ(r.episodes[0].observed, ObservedSkill::kDribblingRotate);
  EXPECT_LT(r.episodes[0].ball_displacement, 0.3);
}

// Two dribblers pinch the ball; the opponent, there first, is its holder. When it backs
// off and the other robot kicks 0.1 s later, that robot had been handling the ball for
// 0.7 s: its maneuver is timed from its first contact, so it is no quick kick (K).
TEST(MatchAnalyzer, KickAfterWinningAPinchedBallIsTimedFromTheFirstContact) {
  ScriptedScene s;
  s.add(TeamColor::kYellow, 7, {0.18, 0}, kPi);
  s.add(TeamColor::kBlue, 1, {-0.5, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kYellow, 7);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  s.robot(TeamColor::kBlue, 1).pos = {0, 0};  // its dribbler on the ball too, the pinch
  s.run(0.6, frames);
  s.attach(TeamColor::kBlue, 1);  // the pinch won: the opponent backs off
  s.robot(TeamColor::kYellow, 7).pos = {0.6, 0.8};
  s.run(0.1, frames);
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze(frames);
  const PossessionEpisode* blue = nullptr;
  for (const auto& e : r.episodes)
    if (e.robot.team == TeamColor::kBlue && e.robot.id == 1u) blue = &e;
  ASSERT_NE(blue, nullptr);
  EXPECT_EQ(blue->end_reason, EpisodeEnd::kKicked);
  EXPECT_NEAR((blue->end - blue->control_start).to_seconds(), 0.7, 0.05);
  EXPECT_NE(blue->observed, ObservedSkill::kKick);
}

TEST(MatchAnalyzer, CirclingTheBallWithoutContactThenKickingIsObservedAnotD) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0.15}, -kPi / 2);  // beside the ball, not touching
  s.add(TeamColor::kBlue, 2, {2.5, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.ball().pos = {0, 0};
  std::vector<world::WorldFrame> frames;
  // Orbit a quarter circle at 0.15 m around the ball, facing it, to end behind it.
  s.run(1.0, frames, [](ScriptedScene& sc, double t) {
    const double a = kPi / 2 + (kPi / 2) * std::min(1.0, t / 0.9);
    auto& r = sc.robot(TeamColor::kBlue, 1);
    r.pos = 0.15 * Eigen::Vector2d(std::cos(a), std::sin(a));
    r.heading = a - kPi;
  });
  s.robot(TeamColor::kBlue, 1).pos = {-0.09, 0};  // steps in to touch it, and kicks
  s.attach(TeamColor::kBlue, 1);
  s.run(0.05, frames);
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze(frames);
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_EQ(r.episodes[0].observed, ObservedSkill::kAlignNonDribbling);
  EXPECT_EQ(r.episodes[0].end_reason, EpisodeEnd::kKicked);
  EXPECT_GT(r.episodes[0].orbit_angle, 1.0);
}

TEST(MatchAnalyzer, AligningBehindAFreeBallFromAfarThenKickingIsObservedAnotD) {
  ScriptedScene s;
  // Blue 1 stops 0.23 m from a free ball (beyond the possession distance, so no team has
  // it), turns to face it and the pass over 0.6 s, then drives in and kicks.
  s.add(TeamColor::kBlue, 1, {-0.23, 0}, kPi / 2);
  s.add(TeamColor::kBlue, 2, {2.5, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.ball().pos = {0, 0};
  std::vector<world::WorldFrame> frames;
  s.run(0.6, frames, [](ScriptedScene& sc, double t) {
    sc.robot(TeamColor::kBlue, 1).heading = (kPi / 2) * (1.0 - std::min(1.0, t / 0.5));
  });
  s.run(0.1, frames,
        [](ScriptedScene& sc, double) { sc.robot(TeamColor::kBlue, 1).pos.x() += 0.014; });
  s.robot(TeamColor::kBlue, 1).pos = {-0.09, 0};
  s.attach(TeamColor::kBlue, 1);
  s.run(0.03, frames);
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze(frames);
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_EQ(r.episodes[0].robot, (RobotId{TeamColor::kBlue, 1}));
  EXPECT_EQ(r.episodes[0].observed, ObservedSkill::kAlignNonDribbling);
  EXPECT_EQ(r.episodes[0].end_reason, EpisodeEnd::kKicked);
  EXPECT_LT(r.episodes[0].contact_fraction, 0.2);
}

// Blue 1 slides round the ball at 0.11 m over 0.45 s, from the ball on its left to the
// ball in front, turning from `start_heading` to face the pass to blue 2 (heading 0), then
// touches the ball and kicks.
AnalysisResult slide_onto_the_ball_and_kick(double start_heading) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, -0.11}, start_heading);
  s.add(TeamColor::kBlue, 2, {2.5, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.ball().pos = {0, 0};
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames, [start_heading](ScriptedScene& sc, double t) {
    const double done = std::min(1.0, t / 0.45);
    const double bearing = (kPi / 2) * (1.0 - done);
    auto& r = sc.robot(TeamColor::kBlue, 1);
    r.pos = -0.11 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    r.heading = start_heading * (1.0 - done);
  });
  s.attach(TeamColor::kBlue, 1);
  s.run(0.03, frames);
  s.kick(3.0);
  s.run(1.5, frames);
  return analyze(frames);
}

// Eq. (1) holds from the start (facing the pass, within d of the ball) though the ball
// is at the robot's side: the SDA runs K, whose controller slides the robot sideways onto
// the ball keeping its heading, and the kicker fires once the ball is in front. No turn,
// no drive in: the robot did not align first.
TEST(MatchAnalyzer, SlidingOntoTheBallAlreadyFacingThePassThenKickingIsObservedK) {
  const auto r = slide_onto_the_ball_and_kick(0.0);
  ASSERT_FALSE(r.episodes.empty());
  const auto& e = r.episodes[0];
  EXPECT_EQ(e.end_reason, EpisodeEnd::kKicked);
  EXPECT_GT((e.end - e.control_start).to_seconds(), 0.4);  // longer than a quick kick
  EXPECT_LT(e.set_after, 0.05);
  EXPECT_EQ(e.observed, ObservedSkill::kKick);
}

// The same slide with the robot turned 40 deg off the pass (away from the ball) at first,
// turning onto it as it goes: it aligned before kicking (A-not-D).
TEST(MatchAnalyzer, SlidingOntoTheBallWhileTurningToThePassIsObservedAnotD) {
  const auto r = slide_onto_the_ball_and_kick(-0.7);
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_GT(r.episodes[0].set_after, 0.3);
  EXPECT_EQ(r.episodes[0].observed, ObservedSkill::kAlignNonDribbling);
}

// D_R approaches a slow ball for a while before its dribbler touches it, so most of the
// episode is without contact; then it turns 120 deg with the ball on the dribbler.
TEST(MatchAnalyzer, TurningWithTheBallAfterALongApproachIsObservedDR) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {-0.24, 0}, 0);
  s.add(TeamColor::kBlue, 2, {-0.09 + 2.5 * std::cos(2 * kPi / 3), 2.5 * std::sin(2 * kPi / 3)}, 0);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.ball().pos = {0, 0};
  std::vector<world::WorldFrame> frames;
  s.run(0.8, frames, [](ScriptedScene& sc, double t) {
    sc.robot(TeamColor::kBlue, 1).pos.x() = -0.24 + 0.14 * std::min(1.0, t / 0.75);
  });
  s.robot(TeamColor::kBlue, 1).pos = {-0.09, 0};
  s.attach(TeamColor::kBlue, 1);
  s.run(0.5, frames, [](ScriptedScene& sc, double t) {
    sc.robot(TeamColor::kBlue, 1).heading = (2 * kPi / 3) * std::min(1.0, t / 0.45);
  });
  s.kick(3.0);
  s.run(1.5, frames);
  auto r = analyze_by_rules(frames);
  ASSERT_FALSE(r.episodes.empty());
  const auto& e = r.episodes[0];
  EXPECT_EQ(e.end_reason, EpisodeEnd::kKicked);
  EXPECT_LT(e.contact_fraction, 0.6);
  EXPECT_GT(e.contact_turn, 1.9);
  EXPECT_EQ(e.observed, ObservedSkill::kDribblingRotate);
}

TEST(MatchAnalyzer, ARobotPassingByAFastBallOpensNoEpisode) {
  ScriptedScene s;
  s.rolling_deceleration = 0;
  s.add(TeamColor::kYellow, 3, {0.5, 0.2}, 0);
  s.ball().pos = {0, 0};
  s.ball().vel = {2.0, 0};  // rolls past yellow 3, 0.2 m away, far faster than it moves
  std::vector<world::WorldFrame> frames;
  s.run(0.6, frames);
  EXPECT_TRUE(analyze(frames).episodes.empty());
}

TEST(MatchAnalyzer, ChasingALooseBallThenShootingAtOnceIsObservedK) {
  ScriptedScene s;
  s.rolling_deceleration = 0;
  auto& r = s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  r.vel = {0.8, 0};
  s.ball().pos = {0.14, 0};  // just ahead of the dribbler, rolling away as fast as the robot
  s.ball().vel = {0.8, 0};
  std::vector<world::WorldFrame> frames;
  s.run(1.5, frames);
  s.attach(TeamColor::kBlue, 1);
  s.run(0.15, frames);
  s.kick(4.0);
  s.run(1.0, frames);
  auto res = analyze(frames);
  ASSERT_FALSE(res.episodes.empty());
  const auto& e = res.episodes[0];
  EXPECT_EQ(e.end_reason, EpisodeEnd::kKicked);
  EXPECT_GT((e.end - e.start).to_seconds(), 1.0);  // held (near, in possession) all along
  EXPECT_EQ(e.observed, ObservedSkill::kKick);     // but controlled only for the last 0.15 s
}

TEST(MatchAnalyzer, EvaluatorSeesTheEpisodeStartFrame) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  int calls = 0;
  auto r = analyze(frames, [&](const world::WorldFrame& f, const PassEvent*, PossessionEpisode& e) {
    ++calls;
    EXPECT_EQ(e.start, f.time);
    e.threat_at_start = true;
  });
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(r.episodes.size(), 1u);
  EXPECT_TRUE(*r.episodes[0].threat_at_start);
}

}  // namespace
}  // namespace skillscope::analyzers

#include "analyzers/skill_replay.h"
#include "skillscope_config.pb.h"

namespace skillscope::analyzers {
namespace {

TEST(SkillReplay, OpponentPressingAtTheStartIsAThreatAndTheSdaChoiceIsRecorded) {
  testing::ScriptedScene s;
  s.add(world::TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(world::TeamColor::kBlue, 2, {2, 1.5}, kPi);
  s.add(world::TeamColor::kYellow, 7, {0.3, 0.05}, kPi);  // right at the ball
  s.set_catcher(world::TeamColor::kBlue, 2, true);
  s.attach(world::TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  auto r = analyze(frames,
                   make_skill_evaluator(skills::SkillsConfig::from_proto(config::SkillsConfig{})));
  ASSERT_FALSE(r.episodes.empty());
  const auto& e = r.episodes[0];
  ASSERT_TRUE(e.threat_at_start);
  EXPECT_TRUE(*e.threat_at_start);
  ASSERT_TRUE(e.d_t_at_start);
  EXPECT_NEAR(*e.d_t_at_start, 0.21, 0.02);
  ASSERT_TRUE(e.sda_skill_planner);
  EXPECT_EQ(e.sda_skill, e.sda_skill_planner);  // no kick: no hindsight target
}

TEST(SkillReplay, FreeCarrierIsNoThreat) {
  testing::ScriptedScene s;
  s.add(world::TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(world::TeamColor::kYellow, 7, {-3, 2}, 0);
  s.attach(world::TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> frames;
  s.run(0.5, frames);
  auto r = analyze(frames,
                   make_skill_evaluator(skills::SkillsConfig::from_proto(config::SkillsConfig{})));
  ASSERT_FALSE(r.episodes.empty());
  EXPECT_FALSE(*r.episodes[0].threat_at_start);
}

TEST(MatchAnalyzer, ALogConcatenatedWithItselfIsTwoSegmentsWithEveryPassTwice) {
  ScriptedScene s;
  s.add(TeamColor::kBlue, 1, {0, 0}, 0);
  s.add(TeamColor::kBlue, 2, {2, 0}, kPi);
  s.set_catcher(TeamColor::kBlue, 2, true);
  s.attach(TeamColor::kBlue, 1);
  std::vector<world::WorldFrame> once;
  s.run(0.1, once);
  s.kick(3.0);
  s.run(2.0, once);
  std::vector<world::WorldFrame> twice = once;
  for (auto f : once) {
    f.segment = 1;  // the same times again, as the reader numbers a concatenated log
    twice.push_back(f);
  }
  const auto r = analyze(twice);
  EXPECT_EQ(r.segments, 2u);
  ASSERT_EQ(r.passes.size(), 2u);
  EXPECT_EQ(r.passes[0].outcome, PassOutcome::kCompleted);
  EXPECT_EQ(r.passes[1].outcome, PassOutcome::kCompleted);
  EXPECT_NEAR(r.running_s, 2 * analyze(once).running_s, 1e-9);
}

}  // namespace
}  // namespace skillscope::analyzers
