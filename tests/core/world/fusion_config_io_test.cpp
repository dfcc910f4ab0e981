// The fusion's part of the config file: its defaults reach WorldOptions, values reach the
// fusion, and a value out of range is refused naming the field.
#include "core/world/fusion_config_io.h"
#include "core/world/world_options.h"

#include <gtest/gtest.h>

#include <google/protobuf/text_format.h>

namespace skillscope::testing {
namespace {

// The options every caller starts from take the proto's defaults (the struct has none).
TEST(FusionConfigProto, WorldOptionsStartFromTheProtoDefaults) {
  const world::FusionConfig c = world::fusion_config_from(config::FusionConfig());
  const world::FusionConfig d = world::WorldOptions{}.fusion;
  EXPECT_EQ(c.cycle_max_span_s, 0.010);
  EXPECT_EQ(c.cycle_max_span_s, d.cycle_max_span_s);
  EXPECT_EQ(c.time_reset_backwards_s, d.time_reset_backwards_s);
  EXPECT_EQ(c.vision_gap_s, d.vision_gap_s);
  EXPECT_EQ(c.min_confidence, d.min_confidence);
  EXPECT_EQ(c.ball_meas_sigma_m, d.ball_meas_sigma_m);
  EXPECT_EQ(c.ball_jerk_sigma, d.ball_jerk_sigma);
  EXPECT_EQ(c.ball_accel_tau_s, d.ball_accel_tau_s);
  EXPECT_EQ(c.ball_accel_sigma, d.ball_accel_sigma);
  EXPECT_EQ(c.ball_max_speed, d.ball_max_speed);
  EXPECT_EQ(c.ball_gate_margin_m, d.ball_gate_margin_m);
  EXPECT_EQ(c.ball_maneuver_nis, d.ball_maneuver_nis);
  EXPECT_EQ(c.ball_maneuver_vel_sigma, d.ball_maneuver_vel_sigma);
  EXPECT_EQ(c.ball_confirm_updates, d.ball_confirm_updates);
  EXPECT_EQ(c.ball_candidate_timeout_s, d.ball_candidate_timeout_s);
  EXPECT_EQ(c.ball_lost_timeout_s, d.ball_lost_timeout_s);
  EXPECT_EQ(c.ball_occluded_timeout_s, d.ball_occluded_timeout_s);
  EXPECT_EQ(c.ball_occlusion_margin_m, d.ball_occlusion_margin_m);
  EXPECT_EQ(c.ball_switch_after_s, d.ball_switch_after_s);
  EXPECT_EQ(c.ball_new_track_min_distance_m, d.ball_new_track_min_distance_m);
  EXPECT_EQ(c.ball_max_tracks, d.ball_max_tracks);
  EXPECT_EQ(c.ball_moved_distance_m, d.ball_moved_distance_m);
  EXPECT_EQ(c.robot_meas_sigma_m, d.robot_meas_sigma_m);
  EXPECT_EQ(c.robot_heading_sigma, d.robot_heading_sigma);
  EXPECT_EQ(c.robot_accel_sigma, d.robot_accel_sigma);
  EXPECT_EQ(c.robot_angular_accel_sigma, d.robot_angular_accel_sigma);
  EXPECT_EQ(c.robot_max_speed, d.robot_max_speed);
  EXPECT_EQ(c.robot_gate_margin_m, d.robot_gate_margin_m);
  EXPECT_EQ(c.robot_reinit_after_s, d.robot_reinit_after_s);
  EXPECT_EQ(c.robot_initial_speed_sigma, d.robot_initial_speed_sigma);
  EXPECT_EQ(c.robot_initial_omega_sigma, d.robot_initial_omega_sigma);
  EXPECT_EQ(c.robot_confirm_updates, d.robot_confirm_updates);
  EXPECT_EQ(c.robot_lost_timeout_s, d.robot_lost_timeout_s);
  EXPECT_EQ(c.max_extrapolation_s, d.max_extrapolation_s);
  EXPECT_EQ(c.robot_radius_m, d.robot_radius_m);
  EXPECT_EQ(c.ball_radius_m, d.ball_radius_m);
  EXPECT_TRUE(world::validate_fusion_config(config::FusionConfig(), "defaults"));
}

TEST(FusionConfigProto, TextOverridesReachTheFusion) {
  config::FusionConfig m;
  ASSERT_TRUE(google::protobuf::TextFormat::ParseFromString(
      "ball_max_speed: 6.5 robot_confirm_updates: 4", &m));
  const world::FusionConfig c = world::fusion_config_from(m);
  EXPECT_EQ(c.ball_max_speed, 6.5);
  EXPECT_EQ(c.robot_confirm_updates, 4);
}

TEST(FusionConfigProto, OutOfRangeValueNamesTheField) {
  config::FusionConfig m;
  m.set_min_confidence(1.5);
  const Status s = world::validate_fusion_config(m, "f.pbtxt");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().to_string().find("fusion.min_confidence"), std::string::npos);
  config::FusionConfig z;
  z.set_ball_meas_sigma_m(0);
  EXPECT_FALSE(world::validate_fusion_config(z, "f.pbtxt"));
}

}  // namespace
}  // namespace skillscope::testing
