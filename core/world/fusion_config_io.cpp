#include "core/world/fusion_config_io.h"

#include <vector>

#include "core/common/declared_ranges.h"

namespace skillscope::world {
Status validate_fusion_config(const config::FusionConfig& m, const std::string& source) {
  return check_declared_ranges(m, "fusion.", source);  // every bound is declared in the proto
}

FusionConfig fusion_config_from(const config::FusionConfig& m) {
  FusionConfig c;
  c.cycle_max_span_s = m.cycle_max_span_s();
  c.time_reset_backwards_s = m.time_reset_backwards_s();
  c.vision_gap_s = m.vision_gap_s();
  c.min_confidence = m.min_confidence();
  c.ball_meas_sigma_m = m.ball_meas_sigma_m();
  c.ball_jerk_sigma = m.ball_jerk_sigma();
  c.ball_accel_tau_s = m.ball_accel_tau_s();
  c.ball_accel_sigma = m.ball_accel_sigma();
  c.ball_max_speed = m.ball_max_speed();
  c.ball_gate_margin_m = m.ball_gate_margin_m();
  c.ball_maneuver_nis = m.ball_maneuver_nis();
  c.ball_maneuver_vel_sigma = m.ball_maneuver_vel_sigma();
  c.ball_confirm_updates = m.ball_confirm_updates();
  c.ball_candidate_timeout_s = m.ball_candidate_timeout_s();
  c.ball_lost_timeout_s = m.ball_lost_timeout_s();
  c.ball_occluded_timeout_s = m.ball_occluded_timeout_s();
  c.ball_occlusion_margin_m = m.ball_occlusion_margin_m();
  c.ball_switch_after_s = m.ball_switch_after_s();
  c.ball_new_track_min_distance_m = m.ball_new_track_min_distance_m();
  c.ball_max_tracks = m.ball_max_tracks();
  c.ball_moved_distance_m = m.ball_moved_distance_m();
  c.ball_smoothing_lag_s = m.ball_smoothing_lag_s();
  c.robot_meas_sigma_m = m.robot_meas_sigma_m();
  c.robot_heading_sigma = m.robot_heading_sigma();
  c.robot_accel_sigma = m.robot_accel_sigma();
  c.robot_angular_accel_sigma = m.robot_angular_accel_sigma();
  c.robot_max_speed = m.robot_max_speed();
  c.robot_gate_margin_m = m.robot_gate_margin_m();
  c.robot_reinit_after_s = m.robot_reinit_after_s();
  c.robot_initial_speed_sigma = m.robot_initial_speed_sigma();
  c.robot_initial_omega_sigma = m.robot_initial_omega_sigma();
  c.robot_confirm_updates = m.robot_confirm_updates();
  c.robot_lost_timeout_s = m.robot_lost_timeout_s();
  c.max_extrapolation_s = m.max_extrapolation_s();
  c.robot_radius_m = m.robot_radius_m();
  c.ball_radius_m = m.ball_radius_m();
  return c;
}

const FusionConfig& default_fusion_config() {
  static const FusionConfig defaults = fusion_config_from(config::FusionConfig{});
  return defaults;
}

}  // namespace skillscope::world
