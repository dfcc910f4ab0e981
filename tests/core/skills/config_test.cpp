#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/skills/config_io.h"
#include "core/skills/skills_config.h"

namespace skillscope::skills {
namespace {

TEST(SkillsConfigFile, EmptyTextGivesThePaperDefaults) {
  auto cfg = parse_config_text("", "empty.pbtxt");
  ASSERT_TRUE(cfg.ok()) << cfg.error().to_string();
  const SkillsConfig c = SkillsConfig::from_proto(cfg->skills());
  EXPECT_NEAR(c.alpha, 40.0 * kPi / 180.0, 1e-12);  // the paper's alpha = 40 deg
  EXPECT_DOUBLE_EQ(c.delta, 0.1);
  EXPECT_DOUBLE_EQ(c.robot_radius, 0.09);
  EXPECT_DOUBLE_EQ(c.ball_radius, 0.0215);
  EXPECT_NEAR(c.dribble_radius(), 0.095, 1e-12);
}

TEST(SkillsConfigFile, GivenValuesOverrideDefaults) {
  auto cfg = parse_config_text(
      "skills { sda { delta: 0.25 m_exit: 0.4 } dribble { alpha_deg: 30 } }", "f.pbtxt");
  ASSERT_TRUE(cfg.ok()) << cfg.error().to_string();
  const SkillsConfig c = SkillsConfig::from_proto(cfg->skills());
  EXPECT_DOUBLE_EQ(c.delta, 0.25);
  EXPECT_DOUBLE_EQ(c.m_exit, 0.4);
  EXPECT_NEAR(c.alpha, kPi / 6, 1e-12);
  EXPECT_DOUBLE_EQ(c.m_enter, 0.5);
}

TEST(SkillsConfigFile, UnknownFieldIsAnErrorNamingIt) {
  auto cfg = parse_config_text("skills { sda { deltaa: 0.2 } }", "bad.pbtxt");
  ASSERT_FALSE(cfg.ok());
  EXPECT_EQ(cfg.error().source, "bad.pbtxt");
  EXPECT_NE(cfg.error().message.find("deltaa"), std::string::npos) << cfg.error().message;
  EXPECT_NE(cfg.error().message.find("line 1"), std::string::npos) << cfg.error().message;
}

TEST(SkillsConfigFile, OutOfRangeValueIsAnErrorNamingTheField) {
  auto cfg = parse_config_text("skills { sda { delta: 1.5 } }", "bad.pbtxt");
  ASSERT_FALSE(cfg.ok());
  EXPECT_NE(cfg.error().message.find("skills.sda.delta"), std::string::npos) << cfg.error().message;
  EXPECT_NE(cfg.error().message.find("1.5"), std::string::npos);

  auto neg = parse_config_text("skills { robot { mu: -0.1 } }", "bad.pbtxt");
  ASSERT_FALSE(neg.ok());
  EXPECT_NE(neg.error().message.find("skills.robot.mu"), std::string::npos);

  auto zero_alpha = parse_config_text("skills { dribble { alpha_deg: 0 } }", "bad.pbtxt");
  ASSERT_FALSE(zero_alpha.ok());
  EXPECT_NE(zero_alpha.error().message.find("skills.dribble.alpha_deg"), std::string::npos);
}

TEST(SkillsConfigFile, InconsistentBiasesAreRejected) {
  auto cfg = parse_config_text("skills { rrt { goal_bias: 0.6 waypoint_bias: 0.6 } }", "b.pbtxt");
  ASSERT_FALSE(cfg.ok());
  EXPECT_NE(cfg.error().message.find("skills.rrt.goal_bias"), std::string::npos);
}

TEST(SkillsConfigFile, CarrierReachBelowTheHoldingDistanceOrNegativeHysteresisIsRejected) {
  auto reach = parse_config_text("skills { carrier { reach: 0.1 max_distance: 0.15 } }", "c.pbtxt");
  ASSERT_FALSE(reach.ok());
  EXPECT_NE(reach.error().message.find("skills.carrier.reach"), std::string::npos)
      << reach.error().message;
  auto hysteresis = parse_config_text("skills { carrier { hysteresis: -0.01 } }", "c.pbtxt");
  ASSERT_FALSE(hysteresis.ok());
  EXPECT_NE(hysteresis.error().message.find("skills.carrier.hysteresis"), std::string::npos);
  EXPECT_TRUE(
      parse_config_text("skills { carrier { hysteresis: 0 reach: 0.1515 } }", "c.pbtxt").ok());
}

TEST(SkillsConfigFile, MalformedTextIsAnErrorWithLine) {
  auto cfg = parse_config_text("skills {\n  sda { delta: }\n", "m.pbtxt");
  ASSERT_FALSE(cfg.ok());
  EXPECT_NE(cfg.error().message.find("malformed"), std::string::npos);
  EXPECT_NE(cfg.error().message.find("line 2"), std::string::npos) << cfg.error().message;
}

TEST(SkillsConfigFile, MissingFileIsAnErrorNamingThePath) {
  auto cfg = load_config_file("/nonexistent/skills.pbtxt");
  ASSERT_FALSE(cfg.ok());
  EXPECT_EQ(cfg.error().source, "/nonexistent/skills.pbtxt");
}

TEST(SkillsConfigFile, DefaultsTextListsEveryFieldAndParsesBack) {
  const std::string text = config_to_text(config::Config());
  EXPECT_NE(text.find("alpha_deg: 40"), std::string::npos) << text;
  EXPECT_NE(text.find("seed: 2015"), std::string::npos);
  EXPECT_NE(text.find("waypoint_cache_size"), std::string::npos);
  auto back = parse_config_text(text, "defaults.pbtxt");
  ASSERT_TRUE(back.ok()) << back.error().to_string();
  EXPECT_EQ(config_hash(*back), config_hash(config::Config()));
}

TEST(ConfigHash, ExplicitDefaultsHashLikeOmittedOnes) {
  auto a = parse_config_text("skills { sda { delta: 0.1 } }", "a");
  auto b = parse_config_text("", "b");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(config_hash(*a), config_hash(*b));
  EXPECT_EQ(config_hash_hex(*a).size(), 16u);
}

TEST(ConfigHash, AnyChangedValueChangesTheHash) {
  auto a = parse_config_text("skills { sda { delta: 0.1 } }", "a");
  auto b = parse_config_text("skills { sda { delta: 0.11 } }", "b");
  auto c = parse_config_text("skills { seed: 7 }", "c");
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_NE(config_hash(*a), config_hash(*b));
  EXPECT_NE(config_hash(*a), config_hash(*c));
}

TEST(ConfigHash, DefaultHashIsPinned) {
  // Results carry this hash: a new value means a default or the canonical serialization
  // changed, which must be deliberate (update docs/skills.md with it).
  EXPECT_EQ(config_hash_hex(config::Config()), "e3b2906f505fbaf2");
  EXPECT_EQ(config_hash(config::Config()), config_hash(with_defaults(config::Config())));
}

}  // namespace
}  // namespace skillscope::skills
