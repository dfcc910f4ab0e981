// The skills engine's parameters as plain SI values (radians), built from the validated
// protobuf config (proto/skillscope_config.proto, which documents each field).
#pragma once

#include <cstdint>

#include "core/motion/ball_model.h"
#include "core/motion/trajectory.h"

namespace skillscope::config {
class SkillsConfig;
}

namespace skillscope::skills {

// Default-constructed values are zero; use defaults() or from_proto().
struct SkillsConfig {
  std::uint64_t seed = 0;
  // Algorithm 1, eq. (1), (2).
  double delta = 0;
  double align_cos = 0;                      // a
  double align_distance = 0;                 // d, m
  double m_enter = 0;                        // M_enter
  double m_exit = 0;                         // M_exit, m
  bool dribble_offensive_half_only = false;  // section 4's rule of the Table 1 games
  bool kick_only = false;                    // K on every decision (the pre-SDA baseline)
  // Robot and ball.
  double robot_radius = 0;  // r_rho
  double ball_radius = 0;   // r_b
  double dribbler_width = 0;
  double center_to_dribbler = 0;
  double mu = 0;
  double g = 0;
  // D_R and D_M.
  double alpha = 0;  // rad
  double gamma = 0;
  double d_min = 0;
  double rotate_omega = 0;
  double turn_in_place_omega = 0;
  double turning_threat_distance = 0;
  double rotate_done = 0;   // rad
  double rotate_speed = 0;  // m/s; 0: D_R orbits the ball
  // ERRT.
  std::uint32_t rrt_max_nodes = 0;
  double rrt_step = 0;
  double rrt_goal_bias = 0;
  double rrt_waypoint_bias = 0;
  std::uint32_t rrt_cache_size = 0;
  double rrt_goal_tolerance = 0;
  double rrt_obstacle_margin = 0;
  double rrt_field_margin = 0;
  // E(pt).
  double angle_mid = 0;    // rad
  double angle_scale = 0;  // rad
  double receive_radius = 0;
  double intercept_margin_mid = 0;
  double intercept_margin_scale = 0;
  double pass_short = 0;
  double pass_long = 0;
  double shot_long = 0;
  double distance_scale = 0;
  double receive_speed = 0;
  double max_kick_speed = 0;
  double kick_delay = 0;
  motion::BallModel ball_model;
  motion::Limits opponent_limits;
  motion::Limits dribble_limits;
  // The robot the SDA runs for (ball_carrier.h).
  double carrier_max_distance = 0;      // m: holds the ball
  double carrier_reach = 0;             // m: goes for a slow ball
  double carrier_claim_ball_speed = 0;  // m/s
  double carrier_hysteresis = 0;        // m
  std::uint32_t chunk_frames = 0;
  double hindsight_horizon = 0;  // s

  // Centre-to-ball distance with the ball on the dribbler: R in eq. (5).
  double dribble_radius() const { return center_to_dribbler + ball_radius; }

  // From a validated message (config_io.h validates); unset fields take the proto's
  // defaults, which are the single source of default values.
  static SkillsConfig from_proto(const config::SkillsConfig& msg);
  // The defaults of proto/skillscope_config.proto.
  static SkillsConfig defaults();
};

}  // namespace skillscope::skills
