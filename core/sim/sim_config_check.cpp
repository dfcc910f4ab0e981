// Range checks of the simulator's config (validate_sim_config in sim_config_io.h).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/common/angles.h"
#include "core/common/range_check.h"
#include "core/sim/sim_config_io.h"

namespace skillscope::sim {
namespace {

using Check = RangeCheck;  // core/common/range_check.h


void add_approach_checks(const std::string& p, const config::ApproachConfig& a,
                         std::vector<Check>& out) {
  out.push_back({p + "standoff", a.standoff(), 0, 2});
  out.push_back({p + "circle_radius", a.circle_radius(), 0, 5, true});
  out.push_back({p + "aligned_rad", a.aligned_rad(), 0, kPi, true});
  out.push_back({p + "max_step_rad", a.max_step_rad(), 0, kPi, true});
  out.push_back({p + "push_depth", a.push_depth(), 0, 0.1});
  out.push_back({p + "avoid_margin", a.avoid_margin(), 0, 2});
  out.push_back({p + "kick_heading_rad", a.kick_heading_rad(), 0, kPi, true});
  out.push_back({p + "kick_lateral", a.kick_lateral(), 0, 1, true});
  out.push_back({p + "kick_drift", a.kick_drift(), 0, 10, true});
}

}  // namespace

Status validate_sim_config(const config::SimConfig& c, const std::string& source) {
  const auto& ph = c.physics();
  const auto& b = c.ball();
  const auto& r = c.robot();
  const auto& d = c.dribbler();
  const auto& k = c.kicker();
  const auto& e = c.experiment();
  const auto& t = c.taker();
  const auto& tm = c.teammate();
  const auto& kp = c.kick_policy();
  const auto& rec = c.recorder();
  const auto& cam = rec.cameras();
  const auto& m = c.match();
  const auto& mr = m.rules();
  std::vector<Check> checks = {
      {"sim.physics.dt", ph.dt(), 1e-5, 0.05},
      {"sim.physics.velocity_iterations", double(ph.velocity_iterations()), 1, 1000},
      {"sim.physics.position_iterations", double(ph.position_iterations()), 1, 1000},
      {"sim.ball.radius", b.radius(), 0.001, 0.2},
      {"sim.ball.mass", b.mass(), 0, 10, true},
      {"sim.ball.acc_slide", b.acc_slide(), -100, -1e-6},
      {"sim.ball.acc_roll", b.acc_roll(), -100, -1e-6},
      {"sim.ball.k_switch", b.k_switch(), 0, 1},
      {"sim.ball.impulse_threshold", b.impulse_threshold(), 0, 10, true},
      {"sim.ball.restitution_robot", b.restitution_robot(), 0, 1},
      {"sim.ball.restitution_wall", b.restitution_wall(), 0, 1},
      {"sim.robot.radius", r.radius(), 0.01, 0.5},
      {"sim.robot.face_distance", r.face_distance(), 0, r.radius(), true},
      {"sim.robot.mass", r.mass(), 0, 100, true},
      {"sim.robot.v_max", r.v_max(), 0, 20, true},
      {"sim.robot.a_max", r.a_max(), 0, 100, true},
      {"sim.robot.omega_max", r.omega_max(), 0, 100, true},
      {"sim.robot.alpha_max", r.alpha_max(), 0, 1000, true},
      {"sim.robot.dribbling_v_max", r.dribbling_v_max(), 0, r.v_max(), true},
      {"sim.robot.dribbling_omega_max", r.dribbling_omega_max(), 0, r.omega_max(), true},
      {"sim.robot.dribbling_alpha_max", r.dribbling_alpha_max(), 0, r.alpha_max(), true},
      {"sim.robot.friction_robot", r.friction_robot(), 0, 10},
      {"sim.dribbler.width", d.width(), 0, 2 * r.radius(), true},
      {"sim.dribbler.zone_behind", d.zone_behind(), 0, 0.1},
      {"sim.dribbler.zone_ahead", d.zone_ahead(), 0, 0.1},
      {"sim.dribbler.mu", d.mu(), 0, 10},
      {"sim.dribbler.g", d.g(), 0, 100, true},
      {"sim.dribbler.backspin_speed", d.backspin_speed(), 0, 50},
      {"sim.dribbler.bar_accel", d.bar_accel(), 0, 100},
      {"sim.dribbler.lateral_grip", d.lateral_grip(), 0, 10},
      {"sim.dribbler.slip_epsilon", d.slip_epsilon(), 0, 10, true},
      {"sim.dribbler.restitution", d.restitution(), 0, 1},
      {"sim.dribbler.touch_tolerance", d.touch_tolerance(), 0, 0.1},
      {"sim.dribbler.spring_omega", d.spring_omega(), 0, 1000},
      {"sim.dribbler.spring_zeta", d.spring_zeta(), 0, 100},
      {"sim.kicker.max_speed", k.max_speed(), 0, 20, true},
      {"sim.kicker.width", k.width(), 0, 2 * r.radius(), true},
      {"sim.kicker.zone_ahead", k.zone_ahead(), 0, 0.1},
      {"sim.kicker.recharge", k.recharge(), 0, 60},
      {"sim.experiment.ball_start_x", e.ball_start_x(), -20, 20},
      {"sim.experiment.ball_start_y", e.ball_start_y(), -20, 20},
      {"sim.experiment.rho_distance_exp1", e.rho_distance_exp1(), 0, 5, true},
      {"sim.experiment.rho_gap_exp2", e.rho_gap_exp2(), 0, 1},
      {"sim.experiment.position_jitter", e.position_jitter(), 0, 1},
      {"sim.experiment.heading_jitter_rad", e.heading_jitter_rad(), 0, kPi},
      {"sim.experiment.teammate_jitter", e.teammate_jitter(), 0, 5},
      {"sim.experiment.control_dt", e.control_dt(), ph.dt(), 1},
      {"sim.experiment.timeout", e.timeout(), 0, 3600, true},
      {"sim.experiment.steal_time", e.steal_time(), 0, 60},
      {"sim.experiment.steal_tolerance", e.steal_tolerance(), 0, 1},
      {"sim.experiment.own_contact_time", e.own_contact_time(), 0, 10},
      {"sim.experiment.min_pass_distance", e.min_pass_distance(), 0, 20},
      {"sim.experiment.receive_bearing_rad", e.receive_bearing_rad(), 0, kPi},
      {"sim.experiment.pass_arrival_speed", e.pass_arrival_speed(), 0, k.max_speed()},
      {"sim.taker.dribbler_range", t.dribbler_range(), 0, 20},
      {"sim.taker.clear_kick_speed", t.clear_kick_speed(), 0, 20, true},
      {"sim.taker.clear_press_distance", t.clear_press_distance(), 0, 5, true},
      {"sim.taker.clear_reach", t.clear_reach(), 0, 5, true},
      {"sim.taker.clear_glance_rad", t.clear_glance_rad(), 0, kPi / 2},
      {"sim.taker.clear_shove", t.clear_shove(), 0, 0.1},
      // The minima first: a NaN minimum is named as itself, not as a bad maximum.
      {"sim.teammate.area_min_x", tm.area_min_x(), -20, 20},
      {"sim.teammate.area_min_y", tm.area_min_y(), -20, 20},
      {"sim.teammate.area_max_x", tm.area_max_x(), tm.area_min_x(), 20},
      {"sim.teammate.area_max_y", tm.area_max_y(), tm.area_min_y(), 20},
      {"sim.teammate.grid_step", tm.grid_step(), 0.01, 10},
      {"sim.teammate.reevaluate", tm.reevaluate(), 0, 60},
      {"sim.teammate.keep_margin_rad", tm.keep_margin_rad(), 0, kPi},
      {"sim.teammate.distance_penalty_rad", tm.distance_penalty_rad(), 0, 10},
      {"sim.teammate.receive_speed", tm.receive_speed(), 0, 20},
      {"sim.teammate.receive_radius", tm.receive_radius(), 0, 20},
      {"sim.teammate.catch_range", tm.catch_range(), 0, 20},
      {"sim.kick_policy.arrival_speed", kp.arrival_speed(), 0, k.max_speed()},
      {"sim.recorder.geometry_period", rec.geometry_period(), 0, 3600, true},
      {"sim.recorder.referee_period", rec.referee_period(), 0, 3600, true},
      {"sim.recorder.start_unix_s", rec.start_unix_s(), 0, 9.2e9},
      {"sim.recorder.cameras.overlap", cam.overlap(), 0, 10},
      {"sim.recorder.cameras.rate_0", cam.rate_0(), 0, 1000, true},
      {"sim.recorder.cameras.rate_1", cam.rate_1(), 0, 1000, true},
      {"sim.recorder.cameras.rate_2", cam.rate_2(), 0, 1000, true},
      {"sim.recorder.cameras.rate_3", cam.rate_3(), 0, 1000, true},
      {"sim.recorder.cameras.phase_0", cam.phase_0(), 0, 1},
      {"sim.recorder.cameras.phase_1", cam.phase_1(), 0, 1},
      {"sim.recorder.cameras.phase_2", cam.phase_2(), 0, 1},
      {"sim.recorder.cameras.phase_3", cam.phase_3(), 0, 1},
      {"sim.recorder.cameras.latency", cam.latency(), 0, 1},
      {"sim.recorder.cameras.network_delay", cam.network_delay(), 0, 1},
      {"sim.recorder.cameras.sigma_position", cam.sigma_position(), 0, 1},
      {"sim.recorder.cameras.sigma_orientation_rad", cam.sigma_orientation_rad(), 0, kPi},
      {"sim.recorder.cameras.miss_probability", cam.miss_probability(), 0, 1},
      {"sim.recorder.cameras.height", cam.height(), 0, 100, true},
      {"sim.recorder.cameras.focal_length", cam.focal_length(), 0, 1e5, true},
      {"sim.match.control_dt", m.control_dt(), ph.dt(), 1},
      {"sim.match.start_jitter", m.start_jitter(), 0, 5},
      {"sim.match.carrier_hysteresis", m.carrier_hysteresis(), 0, 10},
      {"sim.match.support_clearance", m.support_clearance(), 0, 10},
      {"sim.match.yellow_play.press_rate", m.yellow_play().press_rate(), 0, 1},
      {"sim.match.yellow_play.block_distance", m.yellow_play().block_distance(), 0, 5},
      {"sim.match.yellow_play.mark_distance", m.yellow_play().mark_distance(), 0, 5},
      {"sim.match.yellow_play.holder_distance", m.yellow_play().holder_distance(), 0, 2, true},
      {"sim.match.blue_play.press_rate", m.blue_play().press_rate(), 0, 1},
      {"sim.match.blue_play.block_distance", m.blue_play().block_distance(), 0, 5},
      {"sim.match.blue_play.mark_distance", m.blue_play().mark_distance(), 0, 5},
      {"sim.match.blue_play.holder_distance", m.blue_play().holder_distance(), 0, 2, true},
      {"sim.match.truth.reach", m.truth().reach(), 0, 5, true},
      {"sim.match.truth.slow", m.truth().slow(), 0, 20},
      {"sim.match.truth.gap", m.truth().gap(), 0, 10},
      {"sim.match.truth.kick_at_once", m.truth().kick_at_once(), 0, 10},
      {"sim.match.truth.min_skill_time", m.truth().min_skill_time(), 0, 10},
      {"sim.match.truth.kicker_grace", m.truth().kicker_grace(), 0, 10},
      {"sim.match.truth.steal_window", m.truth().steal_window(), 0, 10},
      {"sim.match.truth.deflect_window", m.truth().deflect_window(), 0, 60},
      {"sim.match.start_heading_jitter_rad", m.start_heading_jitter_rad(), 0, kPi},
      {"sim.match.rules.first_stop", mr.first_stop(), 0, 600},
      {"sim.match.rules.kickoff_prepare", mr.kickoff_prepare(), 0, 600},
      {"sim.match.rules.stop_time", mr.stop_time(), 0, 600},
      {"sim.match.rules.goal_stop", mr.goal_stop(), 0, 600},
      {"sim.match.rules.stall_speed", mr.stall_speed(), 0, 20},
      {"sim.match.rules.stall_time", mr.stall_time(), 0, 3600, true},
      {"sim.match.rules.placement_inset", mr.placement_inset(), 0, 2},
      {"sim.match.rules.call_delay", mr.call_delay(), 0, 60},
      {"sim.match.rules.stage_duration", mr.stage_duration(), 0, 36000, true},
  };
  add_approach_checks("sim.taker.approach.", t.approach(), checks);
  add_approach_checks("sim.kick_policy.approach.", kp.approach(), checks);
  return check_ranges(checks, source);
}

}  // namespace skillscope::sim
