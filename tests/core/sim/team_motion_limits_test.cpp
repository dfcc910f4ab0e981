// A team's own motion limits (TeamPlayConfig max_speed, max_accel): read from the config,
// range-checked by name, and applied to that team's robots only.
#include <gtest/gtest.h>

#include <array>

#include "core/sim/sim_config_io.h"
#include "core/sim/sim_world.h"
#include "core/skills/config_io.h"
#include "tests/support/sim_test_util.h"

namespace skillscope::sim {
namespace {

using testing::run_for;

double speed(const SimWorld& w, RobotId id) { return w.robot(id)->vel.norm(); }

TEST(TeamMotionLimits, UnsetTheyLeaveTheRobotConfigsLimits) {
  auto cfg = skills::parse_config_text("", "empty.pbtxt");
  ASSERT_TRUE(cfg.ok());
  auto s = sim_settings_from(cfg->sim(), "empty.pbtxt");
  ASSERT_TRUE(s.ok()) << s.error().to_string();
  EXPECT_FALSE(s->match.yellow_play.max_speed);
  EXPECT_FALSE(s->match.blue_play.max_accel);
}

TEST(TeamMotionLimits, SetTheyReachTheTeamsPlay) {
  auto cfg = skills::parse_config_text(
      "sim { match { blue_play { max_speed: 2.2 max_accel: 3.5 } } }", "fitted.pbtxt");
  ASSERT_TRUE(cfg.ok());
  auto s = sim_settings_from(cfg->sim(), "fitted.pbtxt");
  ASSERT_TRUE(s.ok()) << s.error().to_string();
  EXPECT_EQ(s->match.blue_play.max_speed, 2.2);
  EXPECT_EQ(s->match.blue_play.max_accel, 3.5);
  EXPECT_FALSE(s->match.yellow_play.max_speed);
}

TEST(TeamMotionLimits, OutOfRangeIsRefusedByName) {
  for (const auto& [text, field] : std::array<std::pair<const char*, const char*>, 3>{{
           {"sim { match { blue_play { max_speed: 25 } } }", "sim.match.blue_play.max_speed"},
           {"sim { match { yellow_play { max_speed: 20.5 } } }", "sim.match.yellow_play.max_speed"},
           {"sim { match { blue_play { max_accel: -1 } } }", "sim.match.blue_play.max_accel"},
       }}) {
    auto cfg = skills::parse_config_text(text, "bad.pbtxt");
    ASSERT_TRUE(cfg.ok());
    auto s = sim_settings_from(cfg->sim(), "bad.pbtxt");
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_EQ(s.error().message.rfind(std::string(field) + " = ", 0), 0u) << s.error().message;
  }
}

// 0 is what `config --defaults` prints for them: the robot config's limits, as unset.
TEST(TeamMotionLimits, ZeroKeepsTheRobotConfigsLimits) {
  auto cfg = skills::parse_config_text(
      "sim { match { yellow_play { max_speed: 0 max_accel: 0 } } }", "zero.pbtxt");
  ASSERT_TRUE(cfg.ok());
  auto s = sim_settings_from(cfg->sim(), "zero.pbtxt");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_FALSE(s->match.yellow_play.max_speed.has_value());
  EXPECT_FALSE(s->match.yellow_play.max_accel.has_value());
}

TEST(TeamMotionLimits, ARobotsOwnLimitsCapItsSpeedAndAcceleration) {
  SimWorld w;
  const RobotId slow{world::TeamColor::kBlue, 1}, usual{world::TeamColor::kYellow, 1};
  w.add_robot(slow, {-3, -1}, 0);
  w.add_robot(usual, {-3, 1}, 0);
  w.set_robot_limits(slow, 1.5, 1.0);
  RobotCommand far;
  far.target_pos = {4, -1};
  w.set_command(slow, far);
  far.target_pos = {4, 1};
  w.set_command(usual, far);
  run_for(w, 0.5);
  EXPECT_NEAR(speed(w, slow), 0.5, 0.05);  // 1.0 m/s^2
  EXPECT_NEAR(speed(w, usual), 0.5 * w.params().robot.a_max, 0.1);
  run_for(w, 1.5);
  EXPECT_NEAR(speed(w, slow), 1.5, 0.05);  // capped at its own 1.5 m/s
  EXPECT_GT(speed(w, usual), 2.0);
}

}  // namespace
}  // namespace skillscope::sim
