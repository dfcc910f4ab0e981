#include <gtest/gtest.h>

#include <array>
#include <string>

#include "core/sim/sim_config_io.h"
#include "core/skills/config_io.h"

namespace skillscope::sim {
namespace {

// The values the simulator was tuned with (and the tables in docs/sim.md were measured
// with) before its defaults moved into proto/skillscope_sim.proto.
void expect_tuned_experiment(const ExperimentParams& p) {
  EXPECT_EQ(p.sim.ball.radius, 0.0215);
  EXPECT_EQ(p.sim.ball.mass, 0.046);
  EXPECT_EQ(p.sim.ball.acc_slide, -3.0);
  EXPECT_EQ(p.sim.ball.acc_roll, -0.26);
  EXPECT_EQ(p.sim.ball.k_switch, 0.64);
  EXPECT_EQ(p.sim.ball.impulse_threshold, 0.05);
  EXPECT_EQ(p.sim.ball.restitution_robot, 0.3);
  EXPECT_EQ(p.sim.ball.restitution_wall, 0.55);
  EXPECT_EQ(p.sim.robot.radius, 0.09);
  EXPECT_EQ(p.sim.robot.face_distance, 0.075);
  EXPECT_EQ(p.sim.robot.mass, 2.5);
  EXPECT_EQ(p.sim.robot.v_max, 3.0);
  EXPECT_EQ(p.sim.robot.a_max, 3.0);
  EXPECT_EQ(p.sim.robot.omega_max, 10.0);
  EXPECT_EQ(p.sim.robot.alpha_max, 40.0);
  EXPECT_EQ(p.sim.robot.dribbling_v_max, 1.5);
  EXPECT_EQ(p.sim.robot.dribbling_omega_max, 4.0);
  EXPECT_EQ(p.sim.robot.dribbling_alpha_max, 15.0);
  EXPECT_EQ(p.sim.robot.friction_robot, 0.1);
  EXPECT_EQ(p.sim.dribbler.width, 0.08);
  EXPECT_EQ(p.sim.dribbler.zone_behind, 0.01);
  EXPECT_EQ(p.sim.dribbler.zone_ahead, 0.02);
  EXPECT_EQ(p.sim.dribbler.mu, 0.306);
  EXPECT_EQ(p.sim.dribbler.g, 9.81);
  EXPECT_EQ(p.sim.dribbler.backspin_speed, 2.0);
  EXPECT_EQ(p.sim.dribbler.bar_accel, 1.0);
  EXPECT_EQ(p.sim.dribbler.lateral_grip, 0.5);
  EXPECT_EQ(p.sim.dribbler.slip_epsilon, 0.05);
  EXPECT_EQ(p.sim.dribbler.restitution, 0.05);
  EXPECT_EQ(p.sim.dribbler.touch_tolerance, 0.002);
  EXPECT_EQ(p.sim.dribbler.spring_omega, 60.0);
  EXPECT_EQ(p.sim.dribbler.spring_zeta, 1.0);
  EXPECT_EQ(p.sim.kicker.max_speed, 6.5);
  EXPECT_EQ(p.sim.kicker.width, 0.08);
  EXPECT_EQ(p.sim.kicker.zone_ahead, 0.015);
  EXPECT_EQ(p.sim.kicker.recharge, 0.2);
  EXPECT_EQ(p.sim.physics_dt, 1.0 / 200.0);
  EXPECT_EQ(p.sim.velocity_iterations, 8);
  EXPECT_EQ(p.sim.position_iterations, 3);
  EXPECT_EQ(p.rho_distance_exp1, 0.15);
  EXPECT_EQ(p.rho_gap_exp2, 0.005);
  EXPECT_EQ(p.position_jitter, 0.01);
  EXPECT_EQ(p.heading_jitter, 0.035);
  EXPECT_EQ(p.teammate_jitter, 0.1);
  EXPECT_EQ(p.control_dt, 0.01);
  EXPECT_EQ(p.timeout, 15.0);
  EXPECT_EQ(p.judge.steal_time, 1.0);
  EXPECT_EQ(p.judge.steal_tolerance, 0.005);
  EXPECT_EQ(p.judge.own_contact_time, 0.1);
  EXPECT_EQ(p.min_pass_distance, 0.3);
  EXPECT_EQ(p.judge.receive_bearing, 1.05);
  EXPECT_EQ(p.pass_arrival_speed, 2.0);
  EXPECT_EQ(p.ball_start, Eigen::Vector2d(-1.0, 0.0));
  EXPECT_EQ(p.taker.dribbler_range, 0.3);
  EXPECT_EQ(p.taker.clear_kick_speed, 6.5);
  EXPECT_EQ(p.taker.clear_press_distance, 0.25);
  EXPECT_EQ(p.taker.clear_reach, 0.4);
  EXPECT_EQ(p.taker.clear_glance, 0.48);
  EXPECT_FALSE(p.taker.clear_lead_ball);
  EXPECT_EQ(p.taker.clear_shove, 0.0);
  EXPECT_EQ(p.taker.approach.standoff, 0.12);
  EXPECT_EQ(p.taker.approach.circle_radius, 0.28);
  EXPECT_EQ(p.taker.approach.aligned, 0.26);
  EXPECT_EQ(p.taker.approach.max_step, 1.0);
  EXPECT_EQ(p.taker.approach.push_depth, 0.01);
  EXPECT_EQ(p.taker.approach.avoid_margin, 0.03);
  EXPECT_EQ(p.taker.approach.kick_heading, 0.05);
  EXPECT_EQ(p.taker.approach.kick_lateral, 0.01);
  EXPECT_EQ(p.taker.approach.kick_drift, 0.05);
  EXPECT_EQ(p.kick_policy.approach.standoff, 0.12);
  EXPECT_EQ(p.kick_policy.approach.circle_radius, 0.28);
  EXPECT_EQ(p.kick_policy.approach.aligned, 0.26);
  EXPECT_EQ(p.kick_policy.approach.max_step, 1.0);
  EXPECT_EQ(p.kick_policy.approach.push_depth, 0.01);
  EXPECT_EQ(p.kick_policy.approach.avoid_margin, 0.03);
  EXPECT_EQ(p.kick_policy.approach.kick_heading, 0.05);
  EXPECT_EQ(p.kick_policy.approach.kick_lateral, 0.01);
  EXPECT_EQ(p.kick_policy.approach.kick_drift, 0.05);
  EXPECT_EQ(p.kick_policy.arrival_speed, 1.5);
  EXPECT_EQ(p.teammate.grid_step, 0.25);
  EXPECT_EQ(p.teammate.reevaluate, 0.5);
  EXPECT_EQ(p.teammate.keep_margin, 0.03);
  EXPECT_EQ(p.teammate.distance_penalty, 0.02);
  EXPECT_EQ(p.teammate.receive_speed, 0.3);
  EXPECT_EQ(p.teammate.receive_radius, 1.0);
  EXPECT_EQ(p.teammate.catch_range, 0.3);
  EXPECT_EQ(p.teammate.area_min, Eigen::Vector2d(0.5, -1.5));
  EXPECT_EQ(p.teammate.area_max, Eigen::Vector2d(2.5, 1.5));
}

void expect_tuned_recorder(const RecorderParams& r) {
  EXPECT_EQ(r.cameras.overlap, 0.25);
  EXPECT_EQ(r.cameras.latency, 0.004);
  EXPECT_EQ(r.cameras.network_delay, 0.0008);
  EXPECT_EQ(r.cameras.sigma_position, 0.003);
  EXPECT_EQ(r.cameras.sigma_orientation, 0.0175);
  EXPECT_EQ(r.cameras.miss_probability, 0.03);
  EXPECT_EQ(r.cameras.height, 4.0);
  EXPECT_EQ(r.cameras.focal_length, 600.0);
  EXPECT_EQ(r.cameras.rates, (std::array<double, 4>{60.0, 65.0, 70.0, 75.0}));
  EXPECT_EQ(r.cameras.phases, (std::array<double, 4>{0.0, 0.0041, 0.0083, 0.0127}));
  EXPECT_EQ(r.geometry_period, 3.0);
  EXPECT_EQ(r.referee_period, 0.1);
  EXPECT_EQ(r.start.ns(), Timestamp::from_seconds(1767225600.0).ns());
}

void expect_tuned_match(const MatchParams& m) {
  EXPECT_EQ(m.rules.first_stop, 1.0);
  EXPECT_EQ(m.rules.kickoff_prepare, 2.0);
  EXPECT_EQ(m.rules.stop_time, 1.5);
  EXPECT_EQ(m.rules.goal_stop, 2.5);
  EXPECT_EQ(m.rules.stall_speed, 0.1);
  EXPECT_EQ(m.rules.stall_time, 6.0);
  EXPECT_EQ(m.rules.placement_inset, 0.2);
  EXPECT_EQ(m.rules.call_delay, 0.3);
  EXPECT_EQ(m.control_dt, 1.0 / 60.0);
  EXPECT_EQ(m.start_jitter, 0.25);
  expect_tuned_recorder(m.recorder);
  ExperimentParams p;
  p.sim = m.sim;
  expect_tuned_experiment(p);
  EXPECT_EQ(m.team.teammate.grid_step, 0.25);
  EXPECT_EQ(m.team.carrier_hysteresis, 0.15);  // were TeamController constants
  EXPECT_EQ(m.team.support_clearance, 0.5);
  EXPECT_EQ(m.truth.maneuvers.reach, 0.25);  // ManeuverParams
  EXPECT_EQ(m.truth.maneuvers.slow, 0.5);
  EXPECT_EQ(m.truth.maneuvers.gap, 0.25);  // 0.1 until the team play of 2026-12-17
  EXPECT_EQ(m.truth.maneuvers.kick_at_once, 0.3);
  EXPECT_EQ(m.truth.maneuvers.min_skill_time, 0.1);
  EXPECT_EQ(m.truth.kicker_grace, 0.4);  // were MatchTruth constants
  EXPECT_EQ(m.truth.steal_window, 0.5);
  EXPECT_EQ(m.truth.deflect_window, 1.0);
  EXPECT_EQ(m.start_heading_jitter, 0.5);  // was a literal in run_match
  EXPECT_EQ(m.duration, 60);
  EXPECT_EQ(m.seed, 1u);
}

TEST(SimConfig, DefaultStructsHoldTheValuesTheSimulatorWasTunedWith) {
  expect_tuned_experiment(ExperimentParams{});
  expect_tuned_recorder(RecorderParams{});
  expect_tuned_match(MatchParams{});
}

TEST(SimConfig, EmptyConfigTranslatesToTheTunedValues) {
  auto cfg = skills::parse_config_text("", "empty.pbtxt");
  ASSERT_TRUE(cfg.ok()) << cfg.error().to_string();
  auto s = sim_settings_from(cfg->sim(), "empty.pbtxt");
  ASSERT_TRUE(s.ok()) << s.error().to_string();
  expect_tuned_experiment(s->experiment);
  expect_tuned_recorder(s->recorder);
  expect_tuned_match(s->match);
}

TEST(SimConfig, GivenValuesReachEveryStructThatUsesThem) {
  auto cfg = skills::parse_config_text(
      "sim { dribbler { mu: 0.6 } taker { approach { standoff: 0.2 } clear_press_distance: 0.2 } "
      "teammate { grid_step: 0.5 } recorder { cameras { rate_2: 50 } } "
      "match { rules { stall_time: 4 } } }",
      "f.pbtxt");
  ASSERT_TRUE(cfg.ok()) << cfg.error().to_string();
  auto s = sim_settings_from(cfg->sim(), "f.pbtxt");
  ASSERT_TRUE(s.ok()) << s.error().to_string();
  EXPECT_EQ(s->experiment.sim.dribbler.mu, 0.6);
  EXPECT_EQ(s->match.sim.dribbler.mu, 0.6);
  EXPECT_EQ(s->experiment.sim.dribbler.width, 0.08);
  EXPECT_EQ(s->experiment.taker.approach.standoff, 0.2);
  EXPECT_EQ(s->experiment.taker.clear_press_distance, 0.2);
  EXPECT_EQ(s->experiment.kick_policy.approach.standoff, 0.12);
  EXPECT_EQ(s->experiment.teammate.grid_step, 0.5);
  EXPECT_EQ(s->match.team.teammate.grid_step, 0.5);
  EXPECT_EQ(s->recorder.cameras.rates[2], 50.0);
  EXPECT_EQ(s->match.recorder.cameras.rates[2], 50.0);
  EXPECT_EQ(s->match.rules.stall_time, 4.0);
}

TEST(SimConfig, OutOfRangeValueIsAnErrorNamingTheField) {
  for (const auto& [text, field] : std::array<std::pair<const char*, const char*>, 7>{{
           {"sim { dribbler { width: -0.01 } }", "sim.dribbler.width"},
           {"sim { physics { dt: 0 } }", "sim.physics.dt"},
           {"sim { kick_policy { approach { kick_heading_rad: 0 } } }",
            "sim.kick_policy.approach.kick_heading_rad"},
           {"sim { recorder { cameras { miss_probability: 1.5 } } }",
            "sim.recorder.cameras.miss_probability"},
           {"sim { taker { clear_glance_rad: 2 } }", "sim.taker.clear_glance_rad"},
           {"sim { taker { clear_shove: 0.5 } }", "sim.taker.clear_shove"},
           {"sim { taker { clear_reach: 0 } }", "sim.taker.clear_reach"},
       }}) {
    auto cfg = skills::parse_config_text(text, "bad.pbtxt");
    ASSERT_TRUE(cfg.ok()) << cfg.error().to_string();
    auto s = sim_settings_from(cfg->sim(), "bad.pbtxt");
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_EQ(s.error().source, "bad.pbtxt");
    EXPECT_EQ(s.error().message.rfind(std::string(field) + " = ", 0), 0u) << s.error().message;
  }
}

TEST(SimConfig, DependentBoundsAreChecked) {
  auto cfg = skills::parse_config_text("sim { robot { radius: 0.07 } }", "bad.pbtxt");
  ASSERT_TRUE(cfg.ok());
  auto s = sim_settings_from(cfg->sim(), "bad.pbtxt");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("sim.robot.face_distance"), std::string::npos)
      << s.error().message;
}

TEST(SimConfig, DefaultsTextHasTheSimSection) {
  const std::string text = skills::config_to_text(config::Config());
  EXPECT_NE(text.find("sim {"), std::string::npos);
  EXPECT_NE(text.find("spring_omega: 60"), std::string::npos);
  EXPECT_NE(text.find("start_unix_s: 1767225600"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::sim
