// Every tunable of the vision fusion in SI units (docs/world.md explains each). The defaults are
// the proto's (proto/skillscope_config.proto, FusionConfig); default-constructed values are
// zero: use default_fusion_config() or fusion_config_from().
#pragma once

namespace skillscope::world {

struct FusionConfig {
  // --- Frames: which camera packets make one fused step (one WorldFrame) ---
  // A camera cycle closes when a camera repeats or when a packet's t_capture lies more
  // than this after the cycle's first one. 10 ms is below one period at 60-75 Hz.
  double cycle_max_span_s = 0;
  // A packet older than the last fused step by more than this resets all tracks (the
  // vision clock restarted); a smaller step back drops the packet as late.
  double time_reset_backwards_s = 0;
  // A pause in the vision longer than this drops dead tracks before the next detections.
  double vision_gap_s = 0;
  // Detections below this confidence are ignored (SSL-Vision reports [0, 1]).
  double min_confidence = 0;

  // --- Ball: position, velocity and a decaying acceleration per axis (Singer model) ---
  // The deceleration is estimated, not assumed: real balls slide at ~3 m/s^2 then roll at
  // ~0.3, grSim's decelerates at ~0.7; a fixed friction input is biased on one of them.
  double ball_meas_sigma_m = 0;              // detection noise (grSim and SSL-Vision: ~2-3 mm)
  double ball_jerk_sigma = 0;                // white jerk, m/s^3: how fast deceleration changes
  double ball_accel_tau_s = 0;               // acceleration decay time constant
  double ball_accel_sigma = 0;               // initial and post-kick acceleration uncertainty
  double ball_max_speed = 0;                 // gate reach per second of prediction, m/s
  double ball_gate_margin_m = 0;             // gate reach at zero prediction time
  double ball_maneuver_nis = 0;              // innovation (chi^2, 2 dof) that marks a kick
  double ball_maneuver_vel_sigma = 0;        // velocity uncertainty added on a kick, m/s
  int ball_confirm_updates = 0;              // updates before a candidate can be the ball
  double ball_candidate_timeout_s = 0;       // unconfirmed candidates die this soon
  double ball_lost_timeout_s = 0;            // a confirmed track without detections dies
  double ball_occluded_timeout_s = 0;        // ... unless hidden under a robot
  double ball_occlusion_margin_m = 0;        // hidden when within robot+ball radius + this
  double ball_switch_after_s = 0;            // the chosen ball unseen this long may be replaced
  double ball_new_track_min_distance_m = 0;  // no new candidate this close to a track
  int ball_max_tracks = 0;
  // A track that has moved this far from where it was born is preferred over still ones.
  double ball_moved_distance_m = 0;
  // s of later detections a frame's ball may use (fixed-lag smoother); 0: causal only.
  double ball_smoothing_lag_s = 0;

  // --- Robots: constant-velocity filter on x, y and a separate one on heading ---
  double robot_meas_sigma_m = 0;
  double robot_heading_sigma = 0;        // rad (grSim noise: 2 deg)
  double robot_accel_sigma = 0;          // m/s^2, robots drive at 3-4 m/s^2
  double robot_angular_accel_sigma = 0;  // rad/s^2
  double robot_max_speed = 0;            // gate reach per second, m/s
  double robot_gate_margin_m = 0;
  double robot_reinit_after_s = 0;       // outliers this long replace the track
  double robot_initial_speed_sigma = 0;  // m/s, a new track's unknown velocity
  double robot_initial_omega_sigma = 0;  // rad/s
  int robot_confirm_updates = 0;
  double robot_lost_timeout_s = 0;
  // Beyond this time without a detection a track stops extrapolating its velocity.
  double max_extrapolation_s = 0;

  double robot_radius_m = 0;  // for occlusion (field max_robot_radius when known)
  double ball_radius_m = 0;
};

// The proto's defaults (fusion_config_from of an empty message), built once.
const FusionConfig& default_fusion_config();

}  // namespace skillscope::world
