#include "core/skills/skills_config.h"

#include "core/common/angles.h"
#include "skillscope_config.pb.h"

namespace skillscope::skills {

SkillsConfig SkillsConfig::from_proto(const config::SkillsConfig& m) {
  SkillsConfig c;
  c.seed = m.seed();
  const auto& sda = m.sda();
  c.delta = sda.delta();
  c.align_cos = sda.align_cos();
  c.align_distance = sda.align_distance();
  c.m_enter = sda.m_enter();
  c.m_exit = sda.m_exit();
  c.dribble_offensive_half_only = sda.dribble_offensive_half_only();
  c.kick_only = sda.kick_only();
  const auto& r = m.robot();
  c.robot_radius = r.robot_radius();
  c.ball_radius = r.ball_radius();
  c.dribbler_width = r.dribbler_width();
  c.center_to_dribbler = r.center_to_dribbler();
  c.mu = r.mu();
  c.g = r.g();
  const auto& d = m.dribble();
  c.alpha = d.alpha_deg() * kRadiansPerDegree;
  c.gamma = d.gamma();
  c.d_min = d.d_min();
  c.rotate_omega = d.rotate_omega();
  c.turn_in_place_omega = d.turn_in_place_omega();
  c.turning_threat_distance = d.turning_threat_distance();
  c.rotate_done = d.rotate_done_deg() * kRadiansPerDegree;
  c.rotate_speed = d.rotate_speed();
  const auto& rrt = m.rrt();
  c.rrt_max_nodes = rrt.max_nodes();
  c.rrt_step = rrt.step();
  c.rrt_goal_bias = rrt.goal_bias();
  c.rrt_waypoint_bias = rrt.waypoint_bias();
  c.rrt_cache_size = rrt.waypoint_cache_size();
  c.rrt_goal_tolerance = rrt.goal_tolerance();
  c.rrt_obstacle_margin = rrt.obstacle_margin();
  c.rrt_field_margin = rrt.field_margin();
  const auto& p = m.pass();
  c.angle_mid = p.angle_mid_deg() * kRadiansPerDegree;
  c.angle_scale = p.angle_scale_deg() * kRadiansPerDegree;
  c.receive_radius = p.receive_radius();
  c.intercept_margin_mid = p.intercept_margin_mid();
  c.intercept_margin_scale = p.intercept_margin_scale();
  c.pass_short = p.pass_short();
  c.pass_long = p.pass_long();
  c.shot_long = p.shot_long();
  c.distance_scale = p.distance_scale();
  c.receive_speed = p.receive_speed();
  c.max_kick_speed = p.max_kick_speed();
  c.kick_delay = p.kick_delay();
  c.ball_model.acc_slide = p.ball_acc_slide();
  c.ball_model.acc_roll = p.ball_acc_roll();
  c.ball_model.k_switch = p.ball_k_switch();
  const auto& mo = m.motion();
  c.opponent_limits = {mo.opponent_v_max(), mo.opponent_a_max()};
  c.dribble_limits = {mo.dribble_v_max(), mo.dribble_a_max()};
  c.carrier_max_distance = m.carrier().max_distance();
  c.carrier_reach = m.carrier().reach();
  c.carrier_claim_ball_speed = m.carrier().claim_ball_speed();
  c.carrier_hysteresis = m.carrier().hysteresis();
  c.chunk_frames = m.carrier().chunk_frames();
  c.hindsight_horizon = m.carrier().hindsight_horizon();
  return c;
}

SkillsConfig SkillsConfig::defaults() { return from_proto(config::SkillsConfig()); }

}  // namespace skillscope::skills
