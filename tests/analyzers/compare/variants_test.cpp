// The variants shipped in docs/variants/ parse, validate and are what their names say.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/skills/config_io.h"
#include "core/skills/skills_config.h"
#include "skillscope_config.pb.h"

namespace skillscope::analyzers {
namespace {

const std::string kVariants = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/../docs/variants";

skills::SkillsConfig load(const std::string& name) {
  auto cfg = skills::load_config_file(kVariants + "/" + name);
  EXPECT_TRUE(cfg.ok()) << (cfg.ok() ? "" : cfg.error().to_string());
  return cfg.ok() ? skills::SkillsConfig::from_proto(cfg->skills())
                  : skills::SkillsConfig::defaults();
}

TEST(ShippedVariants, EveryFileParsesAndValidates) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kVariants)) {
    if (e.path().extension() != ".pbtxt") continue;
    ++n;
    auto cfg = skills::load_config_file(e.path().string());
    EXPECT_TRUE(cfg.ok()) << e.path() << ": " << (cfg.ok() ? "" : cfg.error().to_string());
  }
  EXPECT_GE(n, 8);
}

TEST(ShippedVariants, EachChangesWhatItsNameSays) {
  const auto d = skills::SkillsConfig::defaults();
  EXPECT_DOUBLE_EQ(load("delta_paper.pbtxt").delta, 0.1);
  EXPECT_DOUBLE_EQ(load("delta_double.pbtxt").delta, 2 * d.delta);
  EXPECT_DOUBLE_EQ(load("delta_half.pbtxt").delta, d.delta / 2);
  EXPECT_DOUBLE_EQ(load("p_gains_double.pbtxt").m_enter, 2 * d.m_enter);
  EXPECT_DOUBLE_EQ(load("p_gains_double.pbtxt").m_exit, 2 * d.m_exit);
  EXPECT_DOUBLE_EQ(load("p_gains_half.pbtxt").m_enter, d.m_enter / 2);
  EXPECT_DOUBLE_EQ(load("p_gains_half.pbtxt").m_exit, d.m_exit / 2);
  EXPECT_TRUE(load("kick_only.pbtxt").kick_only);
  EXPECT_TRUE(load("offensive_half_dribbling.pbtxt").dribble_offensive_half_only);
  EXPECT_GT(load("dr_forward_circle.pbtxt").rotate_speed, 0);
}

}  // namespace
}  // namespace skillscope::analyzers
