// The one Table 1 function (analyzers/table1.h) on hand-built episodes and passes.
#include "analyzers/table1.h"

#include <gtest/gtest.h>

namespace skillscope::analyzers {
namespace {

using world::TeamColor;

struct Builder {
  AnalysisResult r;
  PossessionEpisode& episode(TeamColor team, ObservedSkill skill, bool kicked,
                             std::optional<bool> threat, double t0) {
    PossessionEpisode e;
    e.robot = {team, 1};
    e.start = Timestamp::from_seconds(t0);
    e.end = Timestamp::from_seconds(t0 + 1);
    e.observed = skill;
    e.end_reason = kicked ? EpisodeEnd::kKicked : EpisodeEnd::kLost;
    e.threat_at_start = threat;
    r.episodes.push_back(e);
    return r.episodes.back();
  }
  // The pass the last episode's kick made.
  PassEvent& pass(PassOutcome outcome, bool shot = false, std::optional<RobotId> receiver = {}) {
    PossessionEpisode& e = r.episodes.back();
    PassEvent p;
    p.kick.kicker = e.robot;
    p.kick.time = e.end;
    p.shot = shot;
    p.outcome = outcome;
    p.receiver = receiver;
    e.pass_index = r.passes.size();
    r.passes.push_back(p);
    return r.passes.back();
  }
};

TEST(Table1, CountsUsesKicksAndThreatenedPassesPerObservedSkill) {
  Builder b;
  b.episode(TeamColor::kBlue, ObservedSkill::kDribblingMove, true, true, 1);
  b.pass(PassOutcome::kCompleted);
  b.episode(TeamColor::kBlue, ObservedSkill::kDribblingMove, true, true, 3);
  b.pass(PassOutcome::kIntercepted);
  b.episode(TeamColor::kBlue, ObservedSkill::kDribblingMove, true, true, 5);
  b.pass(PassOutcome::kGoal, /*shot=*/true);  // a shot is no threatened pass
  b.episode(TeamColor::kBlue, ObservedSkill::kDribblingRotate, false, std::nullopt, 7);
  b.episode(TeamColor::kYellow, ObservedSkill::kKick, true, false, 9);
  const TeamStats blue = team_stats(b.r, TeamColor::kBlue);
  EXPECT_EQ(blue.color, "blue");
  ASSERT_EQ(blue.skills.size(), 4u);
  EXPECT_EQ(blue.skills[0].skill, "K");
  EXPECT_EQ(blue.skills[1].skill, "AnotD");
  const SkillStats& dm = blue.skills[3];
  EXPECT_EQ(dm.skill, "DM");
  EXPECT_EQ(dm.uses_success, 3);
  EXPECT_EQ(dm.uses_total, 3);
  EXPECT_EQ(dm.threat_pass_success, 1);
  EXPECT_EQ(dm.threat_pass_total, 2);
  EXPECT_EQ(dm.threat_unknown, 0);
  const SkillStats& dr = blue.skills[2];
  EXPECT_EQ(dr.uses_success, 0);
  EXPECT_EQ(dr.uses_total, 1);
  EXPECT_EQ(dr.threat_unknown, 1);
  EXPECT_EQ(blue.skills[0].uses_total, 0);  // yellow's K is not blue's
  EXPECT_EQ(team_stats(b.r, TeamColor::kYellow).skills[0].uses_total, 1);
}

TEST(Table1, LeavesOutSetPiecesAndEpisodesWithNoSkill) {
  Builder b;
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 1).set_piece = true;
  b.episode(TeamColor::kBlue, ObservedSkill::kNone, false, true, 3);
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 5);
  const TeamStats blue = team_stats(b.r, TeamColor::kBlue);
  int total = 0;
  for (const auto& s : blue.skills) total += s.uses_total;
  EXPECT_EQ(total, 1);
  EXPECT_FALSE(counts_in_table1(b.r.episodes[0]));
  EXPECT_FALSE(counts_in_table1(b.r.episodes[1]));
}

TEST(Table1, CountsTheUsesLabelledWithLowConfidencePerSkill) {
  Builder b;
  b.episode(TeamColor::kBlue, ObservedSkill::kDribblingMove, true, true, 1).confidence = 0.45;
  b.episode(TeamColor::kBlue, ObservedSkill::kDribblingMove, true, true, 3).confidence = 0.9;
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 5).confidence = kLowConfidence;
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 7).confidence = 0.2;
  b.r.episodes.back().set_piece = true;  // not in Table 1, nor in its low count
  const TeamStats blue = team_stats(b.r, TeamColor::kBlue);
  EXPECT_EQ(blue.skills[3].low_confidence, 1);  // D_M: 0.45
  EXPECT_EQ(blue.skills[0].low_confidence, 0);  // K: exactly the bar is not low
  TeamStats sum = blue;
  add_team_stats(sum, blue);
  EXPECT_EQ(sum.skills[3].low_confidence, 2);
}

TEST(Table1, TheThreatColumnsReadThePassAtTheEpisodesPassIndex) {
  Builder b;
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 1);
  b.pass(PassOutcome::kIntercepted);
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 3);
  b.pass(PassOutcome::kCompleted);
  // Point the first episode at the second pass: the count follows the index.
  b.r.episodes[0].pass_index = 1;
  EXPECT_EQ(pass_of(b.r.episodes[0], b.r.passes), &b.r.passes[1]);
  const SkillStats k = team_stats(b.r, TeamColor::kBlue).skills[0];
  EXPECT_EQ(k.threat_pass_success, 2);
  EXPECT_EQ(k.threat_pass_total, 2);
  // An index past the passes names no pass.
  b.r.episodes[0].pass_index = 7;
  EXPECT_EQ(pass_of(b.r.episodes[0], b.r.passes), nullptr);
}

TEST(Table1, AgreementIsNoneUntilAnEpisodeHasAnSdaChoice) {
  Builder b;
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 1);
  EXPECT_FALSE(team_stats(b.r, TeamColor::kBlue).agreement);
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 3).sda_skill = "K";
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, false, true, 5).sda_skill = "DR";
  const auto a = team_stats(b.r, TeamColor::kBlue).agreement;
  ASSERT_TRUE(a);
  EXPECT_EQ(a->agree_total, 1);
  EXPECT_EQ(a->agree_success, 1);
  EXPECT_EQ(a->differ_total, 1);
  EXPECT_EQ(a->differ_success, 0);
}

TEST(Table1, FiguresCountPassesShotsGoalsInterceptionsAndSteals) {
  Builder b;
  b.r.running_s = 100;
  b.r.blue_possession_s = 60;
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, false, 1);
  b.pass(PassOutcome::kCompleted);
  b.episode(TeamColor::kYellow, ObservedSkill::kKick, true, false, 3);
  b.pass(PassOutcome::kIntercepted, false, RobotId{TeamColor::kBlue, 4});
  b.episode(TeamColor::kYellow, ObservedSkill::kKick, true, false, 5);
  b.pass(PassOutcome::kOwnGoal);  // a goal for blue
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, false, 7);
  b.pass(PassOutcome::kShotMissed, /*shot=*/true);
  b.r.steals.push_back({Timestamp::from_seconds(9), {TeamColor::kBlue, 2}, TeamColor::kYellow});
  const MatchFigures f = team_stats(b.r, TeamColor::kBlue).figures;
  EXPECT_EQ(f.passes, 1);
  EXPECT_EQ(f.passes_completed, 1);
  EXPECT_EQ(f.interceptions, 1);
  EXPECT_EQ(f.shots, 1);
  EXPECT_EQ(f.goals, 1);
  EXPECT_EQ(f.steals, 1);
  EXPECT_DOUBLE_EQ(f.running_s, 100);
  EXPECT_DOUBLE_EQ(f.possession_s, 60);
}

TEST(Table1, AWindowCountsOnlyTheEventsStartingInsideIt) {
  Builder b;
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 1);
  b.pass(PassOutcome::kCompleted);
  b.episode(TeamColor::kBlue, ObservedSkill::kKick, true, true, 10);
  b.pass(PassOutcome::kCompleted);
  const auto early = [](Timestamp t) { return t < Timestamp::from_seconds(5); };
  const TeamStats blue = team_stats(b.r, TeamColor::kBlue, early);
  EXPECT_EQ(blue.skills[0].uses_total, 1);
  EXPECT_EQ(blue.figures.passes, 1);
}

TEST(AddTeamStats, SumsCountsAgreementAndFiguresSkillBySkill) {
  TeamStats a, b;
  a.skills = {{"K", 1, 2, 0, 1, 0}, {"DR", 0, 1, 0, 0, 1}};
  b.skills = {{"DR", 2, 3, 1, 2, 0}, {"DM", 1, 1, 0, 0, 0}};
  b.agreement = Agreement{2, 1, 1, 0};
  a.figures.passes = 3;
  b.figures.passes = 4;
  b.figures.running_s = 10;
  add_team_stats(a, b);
  ASSERT_EQ(a.skills.size(), 3u);
  EXPECT_EQ(a.skills[1].skill, "DR");
  EXPECT_EQ(a.skills[1].uses_success, 2);
  EXPECT_EQ(a.skills[1].uses_total, 4);
  EXPECT_EQ(a.skills[1].threat_pass_total, 2);
  EXPECT_EQ(a.skills[1].threat_unknown, 1);
  EXPECT_EQ(a.skills[2].skill, "DM");
  ASSERT_TRUE(a.agreement.has_value());
  EXPECT_EQ(a.agreement->agree_total, 2);
  EXPECT_EQ(a.figures.passes, 7);
  EXPECT_DOUBLE_EQ(a.figures.running_s, 10);
}

}  // namespace
}  // namespace skillscope::analyzers
