#include "analyzers/config_from_proto.h"

#include <gtest/gtest.h>

#include "analyzers/log_analysis.h"
#include "core/skills/config_io.h"

namespace skillscope::analyzers {
namespace {

// The options every caller starts from take the proto's defaults (the struct has none).
TEST(AnalyzerConfigProto, AnalysisOptionsStartFromTheProtoDefaults) {
  const AnalyzerConfig a = analyzer_config_from(config::AnalyzersConfig{});
  const AnalyzerConfig b = LogAnalysisOptions{}.config;
  EXPECT_EQ(a.kick.window, 0.083);
  EXPECT_EQ(a.possession.near_margin, b.possession.near_margin);
  EXPECT_EQ(a.possession.far_margin, b.possession.far_margin);
  EXPECT_EQ(a.possession.hold_time, b.possession.hold_time);
  EXPECT_EQ(a.possession.release_time, b.possession.release_time);
  EXPECT_EQ(a.possession.steal_time, b.possession.steal_time);
  EXPECT_EQ(a.kick.window, b.kick.window);
  EXPECT_EQ(a.kick.start_radius, b.kick.start_radius);
  EXPECT_EQ(a.kick.end_radius, b.kick.end_radius);
  EXPECT_EQ(a.kick.min_speed, b.kick.min_speed);
  EXPECT_EQ(a.kick.lateral_per_m, b.kick.lateral_per_m);
  EXPECT_EQ(a.kick.rebound_margin, b.kick.rebound_margin);
  EXPECT_EQ(a.kick.arrival_window, b.kick.arrival_window);
  EXPECT_EQ(a.pass.receive_radius, b.pass.receive_radius);
  EXPECT_EQ(a.pass.lane_width, b.pass.lane_width);
  EXPECT_EQ(a.pass.receive_slowdown, b.pass.receive_slowdown);
  EXPECT_NEAR(a.pass.receive_turn, b.pass.receive_turn, 1e-15);
  EXPECT_EQ(a.pass.kicker_grace, b.pass.kicker_grace);
  EXPECT_EQ(a.pass.launch_distance, b.pass.launch_distance);
  EXPECT_EQ(a.pass.stop_speed, b.pass.stop_speed);
  EXPECT_EQ(a.pass.stop_time, b.pass.stop_time);
  EXPECT_EQ(a.pass.min_length, b.pass.min_length);
  EXPECT_EQ(a.pass.max_duration, b.pass.max_duration);
  EXPECT_EQ(a.pass.goal_event_window, b.pass.goal_event_window);
  EXPECT_EQ(a.pass.shot_margin, b.pass.shot_margin);
  EXPECT_EQ(a.observed.kick_at_once, b.observed.kick_at_once);
  EXPECT_NEAR(a.observed.contact_angle, b.observed.contact_angle, 1e-15);
  EXPECT_EQ(a.observed.move_distance, b.observed.move_distance);
  EXPECT_EQ(a.observed.loose_ball_speed, b.observed.loose_ball_speed);
  EXPECT_EQ(a.observed.holder_gap, b.observed.holder_gap);
  EXPECT_EQ(a.observed.press_radius, b.observed.press_radius);
  EXPECT_EQ(a.only_running_play, b.only_running_play);
}

TEST(AnalyzerConfigProto, TextOverridesReachTheAnalyzers) {
  auto cfg = skills::parse_config_text(
      "analyzers { kick { min_speed: 1.5 } observed { contact_angle_deg: 30 } }", "v.pbtxt");
  ASSERT_TRUE(cfg.ok()) << cfg.error().to_string();
  ASSERT_TRUE(validate_analyzer_config(cfg->analyzers(), "v.pbtxt").ok());
  const AnalyzerConfig a = analyzer_config_from(cfg->analyzers());
  EXPECT_DOUBLE_EQ(a.kick.min_speed, 1.5);
  EXPECT_NEAR(a.observed.contact_angle, 30 * 3.14159265358979323846 / 180, 1e-12);
}

TEST(AnalyzerConfigProto, OutOfRangeValueNamesTheField) {
  config::AnalyzersConfig c;
  c.mutable_kick()->set_end_radius(0.05);  // inside start_radius
  const Status s = validate_analyzer_config(c, "bad.pbtxt");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().to_string().find("analyzers.kick.end_radius"), std::string::npos);
  EXPECT_NE(s.error().to_string().find("bad.pbtxt"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::analyzers
