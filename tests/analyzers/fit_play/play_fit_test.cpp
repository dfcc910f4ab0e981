#include "analyzers/fit_play/play_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "analyzers/fit_play/fit_format.h"

namespace skillscope::analyzers::fit_play {
namespace {

using world::TeamColor;

// Spells of a team that presses `press` of them at press_d (tackling `tackle` of the
// pressed ones after `delay` s) and blocks the others at block_d; supporters marking.
TeamSamples made_up(int n, double press, double press_d, double tackle, double delay,
                    double block_d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.02);
  TeamSamples s;
  s.opponent_episodes = n;
  for (int i = 0; i < n; ++i) {
    SpellSample sp;
    sp.duration = 0.5 + 3 * u(rng);
    if (u(rng) < press) {
      sp.press_votes = 20;
      sp.distance = press_d + noise(rng);
      if (u(rng) < tackle && sp.duration > delay) sp.tackle_after = delay + noise(rng);
    } else {
      sp.block_votes = 20;
      sp.distance = block_d + noise(rng);
    }
    sp.support_frames = 40;
    sp.marking_frames = 30;
    for (int k = 0; k < 5; ++k) sp.mark_distances.push_back(static_cast<float>(0.5 + noise(rng)));
    s.spells.push_back(sp);
  }
  // At their free kicks the blocker stands at its block spot (beyond the rule's distance).
  for (int k = 0; k < 6; ++k) s.free_kicks.push_back(block_d + noise(rng));
  for (int k = 0; k < 40; ++k) {
    s.top_speeds.push_back(static_cast<float>(2.0 * (0.8 + 0.2 * u(rng))));
    s.top_accels.push_back(static_cast<float>(2.5 * (0.8 + 0.2 * u(rng))));
  }
  return s;
}

double value(const TeamFit& f, const std::string& field) {
  const ParamFit* p = f.find(field);
  EXPECT_TRUE(p && p->value) << field;
  return p && p->value ? *p->value : NAN;
}

TEST(FitTeam, RecoversTheSharesAndDistancesTheSpellsWereMadeWith) {
  const TeamSamples s = made_up(400, 0.7, 0.35, 0.6, 0.8, 1.1, 5);
  const TeamFit f = fit_team(s, TeamColor::kBlue, {});
  EXPECT_FALSE(f.problem);
  EXPECT_NEAR(value(f, "press_rate"), 0.7, 0.06);
  EXPECT_NEAR(value(f, "press_distance"), 0.35, 0.01);
  EXPECT_NEAR(value(f, "block_distance"), 1.1, 0.03);
  EXPECT_NEAR(value(f, "tackle_delay"), 0.8, 0.02);
  EXPECT_NEAR(value(f, "tackle_rate"), 0.6, 0.08);
  EXPECT_EQ(value(f, "marking"), 1.0);
  EXPECT_NEAR(value(f, "mark_distance"), 0.5, 0.01);
}

TEST(FitTeam, TheFreeKickStandOffIsTheBlockDistanceAndBoundsTheFreeKickDistance) {
  const TeamFit f = fit_team(made_up(200, 0.5, 0.4, 0.5, 1.0, 0.9, 8), TeamColor::kBlue, {});
  const ParamFit* block = f.find("block_distance");
  const ParamFit* fk = f.find("free_kick_distance");
  ASSERT_TRUE(block && block->value && fk);
  EXPECT_NEAR(*block->value, 0.9, 0.03);
  EXPECT_EQ(block->samples, 6);  // the free kicks
  EXPECT_TRUE(block->written);
  EXPECT_FALSE(fk->value);
  EXPECT_NE(fk->note.find("at most "), std::string::npos) << fk->note;
}

TEST(FitTeam, WithoutFreeKicksTheOpenPlayBlockDistanceIsShownNotWritten) {
  TeamSamples s = made_up(200, 0.5, 0.4, 0.5, 1.0, 0.9, 9);
  s.free_kicks.clear();
  const TeamFit f = fit_team(s, TeamColor::kBlue, {});
  const ParamFit* block = f.find("block_distance");
  ASSERT_TRUE(block && block->value);
  EXPECT_FALSE(block->written);
  const auto part = to_pbtxt({f}, "no_free_kicks.log");
  ASSERT_TRUE(part);
  EXPECT_EQ(part->find("block_distance"), std::string::npos);
}

TEST(FitTeam, TheRatesThatFailTheirCheckAreShownButNotWritten) {
  const TeamFit f = fit_team(made_up(300, 0.7, 0.35, 0.6, 0.8, 1.1, 10), TeamColor::kYellow, {});
  for (const char* field : {"press_rate", "tackle_rate", "tackle_delay"}) {
    const ParamFit* p = f.find(field);
    ASSERT_TRUE(p && p->value) << field;
    EXPECT_FALSE(p->written) << field;
  }
  const auto part = to_pbtxt({f}, "x.log");
  ASSERT_TRUE(part);
  EXPECT_EQ(part->find("press_rate"), std::string::npos);
  EXPECT_NE(part->find("press_distance"), std::string::npos);
  EXPECT_NE(to_table({f}, {"x.log"}).find("(not in the part)"), std::string::npos);
}

TEST(FitTeam, IntervalsHoldTheEstimateAndNarrowWithMoreSpells) {
  const TeamFit few = fit_team(made_up(60, 0.5, 0.4, 0.5, 1.0, 0.8, 1), TeamColor::kBlue, {});
  const TeamFit many = fit_team(made_up(600, 0.5, 0.4, 0.5, 1.0, 0.8, 1), TeamColor::kBlue, {});
  const ParamFit* a = few.find("press_rate");
  const ParamFit* b = many.find("press_rate");
  ASSERT_TRUE(a && a->value && b && b->value);
  EXPECT_LE(a->lo, *a->value);
  EXPECT_GE(a->hi, *a->value);
  EXPECT_GT(a->se, 0);
  EXPECT_LT(b->se, a->se);
  EXPECT_LT(b->hi - b->lo, a->hi - a->lo);
}

TEST(FitTeam, TheSameSamplesGiveTheSameFit) {
  const TeamSamples s = made_up(100, 0.5, 0.4, 0.5, 1.0, 0.8, 2);
  const auto a = to_json({fit_team(s, TeamColor::kYellow, {})}, {"x.log"});
  const auto b = to_json({fit_team(s, TeamColor::kYellow, {})}, {"x.log"});
  EXPECT_EQ(a, b);
}

TEST(FitTeam, AnOpponentWithoutPossessionsFitsNothingAndSaysWhy) {
  TeamSamples s;
  for (int k = 0; k < 40; ++k) s.top_speeds.push_back(2.0f), s.top_accels.push_back(2.0f);
  const TeamFit f = fit_team(s, TeamColor::kYellow, {});
  ASSERT_TRUE(f.problem);
  EXPECT_NE(f.problem->find("never held the ball"), std::string::npos);
  for (const auto& p : f.params) EXPECT_FALSE(p.value) << p.field;
  const auto part = to_pbtxt({f}, "empty.log");
  ASSERT_TRUE(part) << part.error().to_string();
  EXPECT_EQ(part->find("press_rate"), std::string::npos);
  EXPECT_EQ(part->find("max_speed"), std::string::npos);
  EXPECT_EQ(part->find("yellow_play"), std::string::npos);  // not even an empty one
  EXPECT_NE(to_table({f}, {"empty.log"}).find("nothing fitted"), std::string::npos);
}

TEST(FitTeam, TooFewSpellsLeaveTheRatesOutAndSayWhy) {
  const TeamFit f = fit_team(made_up(4, 0.5, 0.4, 0.5, 1.0, 0.8, 3), TeamColor::kBlue, {});
  const ParamFit* p = f.find("press_rate");
  ASSERT_TRUE(p);
  EXPECT_FALSE(p->value);
  EXPECT_NE(p->note.find("too few spells"), std::string::npos);
  const auto part = to_pbtxt({f}, "short.log");
  ASSERT_TRUE(part);
  EXPECT_EQ(part->find("press_rate"), std::string::npos);
}

TEST(FitFormat, ThePartIsTheSimulatorsTeamPlayOfEachTeam) {
  const TeamFit y = fit_team(made_up(200, 0.3, 0.4, 0.5, 1.0, 0.9, 4), TeamColor::kYellow, {});
  const TeamFit b = fit_team(made_up(200, 0.8, 0.3, 0.5, 1.0, 0.6, 5), TeamColor::kBlue, {});
  const auto part = to_pbtxt({y, b}, "two.log");
  ASSERT_TRUE(part) << part.error().to_string();
  EXPECT_NE(part->find("sim {"), std::string::npos);
  EXPECT_NE(part->find("match {"), std::string::npos);
  EXPECT_NE(part->find("yellow_play {"), std::string::npos);
  EXPECT_NE(part->find("blue_play {"), std::string::npos);
  EXPECT_NE(part->find("marking: true"), std::string::npos);
  EXPECT_NE(part->find("max_speed:"), std::string::npos);
  EXPECT_EQ(part->find("holder_distance"), std::string::npos);  // not estimated
}

TEST(FitFormat, AFittedValueOutOfRangeIsRefusedByName) {
  TeamFit f = fit_team(made_up(100, 0.5, 0.4, 0.5, 1.0, 0.8, 6), TeamColor::kBlue, {});
  for (auto& p : f.params) {
    if (p.field == "max_speed") p.value = 25.0;  // the range is (0, 20]
  }
  const auto part = to_pbtxt({f}, "fast.log");
  ASSERT_FALSE(part);
  EXPECT_NE(part.error().message.find("sim.match.blue_play.max_speed"), std::string::npos)
      << part.error().message;
  EXPECT_EQ(part.error().source, "fast.log");
}

}  // namespace
}  // namespace skillscope::analyzers::fit_play
