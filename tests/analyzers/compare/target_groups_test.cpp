// Which variants share the planner's targets: equal skills parts but for skills.sda.
#include "analyzers/compare/target_groups.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/skills/config_io.h"

namespace skillscope::analyzers {
namespace {

config::Config parse(const std::string& text) {
  auto c = skills::parse_config_text(text, "test");
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().to_string());
  return c.ok() ? *c : config::Config();
}

TEST(PlannerTargetGroups, TwoDefaultConfigsShareOneGroup) {
  EXPECT_EQ(planner_target_groups({config::Config(), config::Config()}),
            (std::vector<std::size_t>{0, 0}));
}

TEST(PlannerTargetGroups, ConfigsThatDifferOnlyInTheSdaShareTheirTargets) {
  const auto groups = planner_target_groups(
      {config::Config(), parse("skills { sda { delta: 0.2 m_enter: 1.0 kick_only: true } }"),
       parse("skills { sda { align_cos: 0.9 } } analyzers { possession { hold_time: 0.2 } }")});
  EXPECT_EQ(groups, (std::vector<std::size_t>{0, 0, 0}));
}

TEST(PlannerTargetGroups, AConfigThatChangesWhatThePlannerReadsHasItsOwnGroup) {
  const auto groups =
      planner_target_groups({config::Config(), parse("skills { pass { receive_radius: 0.5 } }"),
                             parse("skills { sda { delta: 0.3 } }"), parse("skills { seed: 7 }"),
                             parse("skills { pass { receive_radius: 0.5 } sda { delta: 0.3 } }")});
  // In order of first appearance: the defaults, the pass change, then the seed.
  EXPECT_EQ(groups, (std::vector<std::size_t>{0, 1, 0, 2, 1}));
}

TEST(PlannerTargetGroups, ADefaultSpelledOutGroupsWithOneLeftOut) {
  const auto groups = planner_target_groups(
      {parse("skills { pass { receive_radius: 0.3 } seed: 2015 }"), config::Config()});
  EXPECT_EQ(groups, (std::vector<std::size_t>{0, 0}));
}

TEST(PlannerTargetGroups, NoConfigsNoGroups) { EXPECT_TRUE(planner_target_groups({}).empty()); }

}  // namespace
}  // namespace skillscope::analyzers
