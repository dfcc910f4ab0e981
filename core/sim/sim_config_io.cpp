#include "core/sim/sim_config_io.h"

namespace skillscope::sim {

SimParams sim_params_from(const config::SimConfig& cfg) {
  SimParams s;
  const auto& ph = cfg.physics();
  s.physics_dt = ph.dt();
  s.velocity_iterations = ph.velocity_iterations();
  s.position_iterations = ph.position_iterations();
  const auto& b = cfg.ball();
  s.ball.radius = b.radius();
  s.ball.mass = b.mass();
  s.ball.acc_slide = b.acc_slide();
  s.ball.acc_roll = b.acc_roll();
  s.ball.k_switch = b.k_switch();
  s.ball.impulse_threshold = b.impulse_threshold();
  s.ball.restitution_robot = b.restitution_robot();
  s.ball.restitution_wall = b.restitution_wall();
  const auto& r = cfg.robot();
  s.robot.radius = r.radius();
  s.robot.face_distance = r.face_distance();
  s.robot.mass = r.mass();
  s.robot.v_max = r.v_max();
  s.robot.a_max = r.a_max();
  s.robot.omega_max = r.omega_max();
  s.robot.alpha_max = r.alpha_max();
  s.robot.dribbling_v_max = r.dribbling_v_max();
  s.robot.dribbling_omega_max = r.dribbling_omega_max();
  s.robot.dribbling_alpha_max = r.dribbling_alpha_max();
  s.robot.friction_robot = r.friction_robot();
  const auto& d = cfg.dribbler();
  s.dribbler.width = d.width();
  s.dribbler.zone_behind = d.zone_behind();
  s.dribbler.zone_ahead = d.zone_ahead();
  s.dribbler.mu = d.mu();
  s.dribbler.g = d.g();
  s.dribbler.backspin_speed = d.backspin_speed();
  s.dribbler.bar_accel = d.bar_accel();
  s.dribbler.lateral_grip = d.lateral_grip();
  s.dribbler.slip_epsilon = d.slip_epsilon();
  s.dribbler.restitution = d.restitution();
  s.dribbler.touch_tolerance = d.touch_tolerance();
  s.dribbler.spring_omega = d.spring_omega();
  s.dribbler.spring_zeta = d.spring_zeta();
  const auto& k = cfg.kicker();
  s.kicker.max_speed = k.max_speed();
  s.kicker.width = k.width();
  s.kicker.zone_ahead = k.zone_ahead();
  s.kicker.recharge = k.recharge();
  return s;
}

ApproachParams approach_params_from(const config::ApproachConfig& m) {
  ApproachParams a;
  a.standoff = m.standoff();
  a.circle_radius = m.circle_radius();
  a.aligned = m.aligned_rad();
  a.max_step = m.max_step_rad();
  a.push_depth = m.push_depth();
  a.avoid_margin = m.avoid_margin();
  a.kick_heading = m.kick_heading_rad();
  a.kick_lateral = m.kick_lateral();
  a.kick_drift = m.kick_drift();
  return a;
}

TakerParams taker_params_from(const config::TakerConfig& m) {
  TakerParams t;
  t.dribbler_range = m.dribbler_range();
  t.clear_kick_speed = m.clear_kick_speed();
  t.clear_press_distance = m.clear_press_distance();
  t.clear_reach = m.clear_reach();
  t.clear_glance = m.clear_glance_rad();
  t.clear_lead_ball = m.clear_lead_ball();
  t.clear_shove = m.clear_shove();
  t.drive_around_robots = m.drive_around_robots();
  t.approach = approach_params_from(m.approach());
  return t;
}

TeammateParams teammate_params_from(const config::TeammateConfig& m) {
  TeammateParams t;
  t.area_min = {m.area_min_x(), m.area_min_y()};
  t.area_max = {m.area_max_x(), m.area_max_y()};
  t.grid_step = m.grid_step();
  t.reevaluate = m.reevaluate();
  t.keep_margin = m.keep_margin_rad();
  t.distance_penalty = m.distance_penalty_rad();
  t.receive_speed = m.receive_speed();
  t.receive_radius = m.receive_radius();
  t.catch_range = m.catch_range();
  return t;
}

KickPolicyParams kick_policy_params_from(const config::KickPolicyConfig& m) {
  KickPolicyParams k;
  k.arrival_speed = m.arrival_speed();
  k.approach = approach_params_from(m.approach());
  return k;
}

ExperimentParams experiment_params_from(const config::SimConfig& cfg) {
  ExperimentParams p;
  p.sim = sim_params_from(cfg);
  const auto& e = cfg.experiment();
  p.ball_start = {e.ball_start_x(), e.ball_start_y()};
  p.rho_distance_exp1 = e.rho_distance_exp1();
  p.rho_gap_exp2 = e.rho_gap_exp2();
  p.position_jitter = e.position_jitter();
  p.heading_jitter = e.heading_jitter_rad();
  p.teammate_jitter = e.teammate_jitter();
  p.control_dt = e.control_dt();
  p.timeout = e.timeout();
  p.judge = judge_params_from(e);
  p.min_pass_distance = e.min_pass_distance();
  p.pass_arrival_speed = e.pass_arrival_speed();
  p.taker = taker_params_from(cfg.taker());
  p.kick_policy = kick_policy_params_from(cfg.kick_policy());
  p.teammate = teammate_params_from(cfg.teammate());
  return p;
}

CameraParams camera_params_from(const config::CameraConfig& m) {
  CameraParams c;
  c.overlap = m.overlap();
  c.rates = {m.rate_0(), m.rate_1(), m.rate_2(), m.rate_3()};
  c.phases = {m.phase_0(), m.phase_1(), m.phase_2(), m.phase_3()};
  c.latency = m.latency();
  c.network_delay = m.network_delay();
  c.sigma_position = m.sigma_position();
  c.sigma_orientation = m.sigma_orientation_rad();
  c.miss_probability = m.miss_probability();
  c.height = m.height();
  c.focal_length = m.focal_length();
  return c;
}

RecorderParams recorder_params_from(const config::RecorderConfig& m) {
  RecorderParams r;
  r.cameras = camera_params_from(m.cameras());
  r.geometry_period = m.geometry_period();
  r.referee_period = m.referee_period();
  r.start = Timestamp::from_seconds(m.start_unix_s());
  return r;
}

MatchRules match_rules_from(const config::MatchRulesConfig& m) {
  MatchRules r;
  r.first_stop = m.first_stop();
  r.kickoff_prepare = m.kickoff_prepare();
  r.stop_time = m.stop_time();
  r.goal_stop = m.goal_stop();
  r.stall_speed = m.stall_speed();
  r.stall_time = m.stall_time();
  r.placement_inset = m.placement_inset();
  r.call_delay = m.call_delay();
  r.stage_duration = m.stage_duration();
  r.placement_tolerance = m.placement_tolerance();
  r.placement_timeout = m.placement_timeout();
  r.placement_clearance = m.placement_clearance();
  r.crash_speed = m.crash_speed();
  r.crash_cooldown = m.crash_cooldown();
  r.half_time = m.half_time();
  r.side_change_stop = m.side_change_stop();
  return r;
}

TeamPlay team_play_from(const config::TeamPlayConfig& m) {
  TeamPlay t;
  t.press_rate = m.press_rate();
  t.block_distance = m.block_distance();
  t.marking = m.marking();
  t.mark_distance = m.mark_distance();
  t.holder_distance = m.holder_distance();
  t.press_distance = m.press_distance();
  t.tackle_rate = m.tackle_rate();
  t.tackle_delay = m.tackle_delay();
  t.free_kick_distance = m.free_kick_distance();
  t.free_kick_moved = m.free_kick_moved();
  t.placement_speed = m.placement_speed();
  t.placement_release = m.placement_release();
  t.placement_back_off = m.placement_back_off();
  if (m.max_speed() > 0) t.max_speed = m.max_speed();  // 0: the robot config's limits
  if (m.max_accel() > 0) t.max_accel = m.max_accel();
  return t;
}

MatchParams match_params_from(const config::SimConfig& cfg) {
  MatchParams p;
  p.control_dt = cfg.match().control_dt();
  p.start_jitter = cfg.match().start_jitter();
  p.rules = match_rules_from(cfg.match().rules());
  p.sim = sim_params_from(cfg);
  p.team.carrier_hysteresis = cfg.match().carrier_hysteresis();
  p.team.support_clearance = cfg.match().support_clearance();
  p.team.teammate = teammate_params_from(cfg.teammate());
  p.yellow_play = team_play_from(cfg.match().yellow_play());
  p.blue_play = team_play_from(cfg.match().blue_play());
  const auto& t = cfg.match().truth();
  p.truth.maneuvers.reach = t.reach();
  p.truth.maneuvers.slow = t.slow();
  p.truth.maneuvers.gap = t.gap();
  p.truth.maneuvers.kick_at_once = t.kick_at_once();
  p.truth.maneuvers.min_skill_time = t.min_skill_time();
  p.truth.kicker_grace = t.kicker_grace();
  p.truth.steal_window = t.steal_window();
  p.truth.deflect_window = t.deflect_window();
  p.start_heading_jitter = cfg.match().start_heading_jitter_rad();
  p.recorder = recorder_params_from(cfg.recorder());
  return p;
}

Result<SimSettings> sim_settings_from(const config::SimConfig& cfg, const std::string& source) {
  if (Status st = validate_sim_config(cfg, source); !st) return st.error();
  SimSettings s;
  s.experiment = experiment_params_from(cfg);
  s.recorder = recorder_params_from(cfg.recorder());
  s.match = match_params_from(cfg);
  return s;
}

}  // namespace skillscope::sim
