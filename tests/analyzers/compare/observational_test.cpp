#include "analyzers/compare/observational.h"

#include <gtest/gtest.h>

namespace skillscope::analyzers {
namespace {

using skills::Skill;
using world::TeamColor;

PossessionEpisode episode(std::uint32_t robot, double start_s, ObservedSkill observed, bool kicked,
                          std::optional<bool> threat) {
  PossessionEpisode ep;
  ep.robot = {TeamColor::kYellow, robot};
  ep.start = Timestamp::from_seconds(start_s);
  ep.end = Timestamp::from_seconds(start_s + 1);
  ep.observed = observed;
  ep.end_reason = kicked ? EpisodeEnd::kKicked : EpisodeEnd::kLost;
  ep.threat_at_start = threat;
  return ep;
}

VariantDecision decision(std::uint32_t robot, double t, Skill s) {
  VariantDecision d;
  d.time = Timestamp::from_seconds(t);
  d.team = TeamColor::kYellow;
  d.robot = robot;
  d.skill = s;
  return d;
}

TEST(EpisodeChoices, TakeEachVariantsFirstDecisionOfTheRobotInsideTheEpisode) {
  const std::vector<PossessionEpisode> eps = {episode(1, 10, ObservedSkill::kKick, true, true)};
  const std::vector<std::vector<VariantDecision>> rows = {
      {decision(1, 9.5, Skill::kDribbleMove), decision(1, 10.2, Skill::kKick),
       decision(1, 10.5, Skill::kDribbleRotate)},
      {decision(2, 10.2, Skill::kKick)},  // another robot: no choice for this episode
  };
  const auto c = episode_choices(eps, rows);
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(c[0].choices.size(), 2u);
  EXPECT_EQ(c[0].choices[0], Skill::kKick);
  EXPECT_FALSE(c[0].choices[1]);
}

TEST(EpisodeChoices, SetPiecesAndEpisodesWithoutAnObservedSkillAreLeftOut) {
  auto set_piece = episode(1, 10, ObservedSkill::kKick, true, false);
  set_piece.set_piece = true;
  const std::vector<PossessionEpisode> eps = {set_piece,
                                              episode(1, 20, ObservedSkill::kNone, true, false)};
  EXPECT_TRUE(episode_choices(eps, {{decision(1, 10, Skill::kKick)}}).empty());
}

TEST(ObservationalEstimate, CountsMatchedEpisodesAndTheirSuccessesPerThreatSplit) {
  std::vector<EpisodeChoice> eps;
  auto add = [&](ObservedSkill o, bool success, std::optional<bool> threat, Skill a, Skill b) {
    EpisodeChoice c;
    c.observed = o;
    c.success = success;
    c.threat = threat;
    c.choices = {a, b};
    eps.push_back(c);
  };
  add(ObservedSkill::kDribblingRotate, true, true, Skill::kDribbleRotate, Skill::kKick);
  add(ObservedSkill::kDribblingRotate, false, true, Skill::kDribbleRotate, Skill::kKick);
  add(ObservedSkill::kKick, true, false, Skill::kDribbleRotate, Skill::kKick);
  add(ObservedSkill::kKick, true, std::nullopt, Skill::kKick, Skill::kKick);
  const auto est = observational_estimate(eps, 2);
  ASSERT_EQ(est.size(), 2u);
  const auto& a_all = est[0].cells[static_cast<int>(ThreatSplit::kAll)];
  EXPECT_EQ(a_all.matched, 3u);
  EXPECT_EQ(a_all.successes, 2u);
  const auto& a_threat = est[0].cells[static_cast<int>(ThreatSplit::kThreat)];
  EXPECT_EQ(a_threat.matched, 2u);
  EXPECT_EQ(a_threat.successes, 1u);
  const auto& b_all = est[1].cells[static_cast<int>(ThreatSplit::kAll)];
  EXPECT_EQ(b_all.matched, 2u);
  EXPECT_EQ(b_all.successes, 2u);
  EXPECT_EQ(est[1].cells[static_cast<int>(ThreatSplit::kNoThreat)].matched, 1u);
  EXPECT_EQ(est[1].cells[static_cast<int>(ThreatSplit::kThreat)].matched,
            0u);  // unknown threat only in "all"
  EXPECT_NEAR(a_all.ci.lo, wilson_interval(2, 3).lo, 1e-12);
}

}  // namespace
}  // namespace skillscope::analyzers
