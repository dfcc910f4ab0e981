#include "analyzers/config_from_proto.h"

#include <cmath>
#include <vector>

#include "core/common/angles.h"
#include "core/common/range_check.h"

namespace skillscope::analyzers {
namespace {
using Check = RangeCheck;  // core/common/range_check.h
}  // namespace

Status validate_analyzer_config(const config::AnalyzersConfig& c, const std::string& source) {
  const auto& p = c.possession();
  const auto& k = c.kick();
  const auto& s = c.pass();
  const auto& o = c.observed();
  const std::vector<Check> checks = {
      {"analyzers.possession.near_margin", p.near_margin(), 0, 1},
      {"analyzers.possession.far_margin", p.far_margin(), p.near_margin(), 2},
      {"analyzers.possession.hold_time", p.hold_time(), 0, 10},
      {"analyzers.possession.release_time", p.release_time(), 0, 60},
      {"analyzers.possession.max_ball_height", p.max_ball_height(), 0, 5},
      {"analyzers.possession.robot_radius", p.robot_radius(), 0.01, 0.5},
      {"analyzers.possession.ball_radius", p.ball_radius(), 0.001, 0.2},
      {"analyzers.possession.steal_time", p.steal_time(), 0, 60},
      {"analyzers.possession.steal_tolerance", p.steal_tolerance(), 0, 0.5},
      {"analyzers.kick.window", k.window(), 0.01, 1},
      {"analyzers.kick.speed_window", k.speed_window(), k.window(), 2},
      {"analyzers.kick.start_radius", k.start_radius(), 0.05, 1},
      {"analyzers.kick.end_radius", k.end_radius(), k.start_radius(), 2},
      {"analyzers.kick.min_speed", k.min_speed(), 0, 20},
      {"analyzers.kick.recede_tolerance", k.recede_tolerance(), 0, 0.1},
      {"analyzers.kick.chip_height", k.chip_height(), 0, 1},
      {"analyzers.kick.min_ahead", k.min_ahead(), 0, 1},
      {"analyzers.kick.lateral", k.lateral(), 0, 1},
      {"analyzers.kick.lateral_per_m", k.lateral_per_m(), 0, 5},
      {"analyzers.kick.min_separation", k.min_separation(), 0, 5},
      {"analyzers.kick.rebound_margin", k.rebound_margin(), 0, 20},
      {"analyzers.kick.arrival_window", k.arrival_window(), 0.02, 1},
      {"analyzers.kick.replay_margin", k.replay_margin(), 0, 5},
      {"analyzers.pass.receive_radius", s.receive_radius(), 0.05, 1},
      {"analyzers.pass.receive_slowdown", s.receive_slowdown(), 0, 1},
      {"analyzers.pass.receive_turn_deg", s.receive_turn_deg(), 0, 180},
      {"analyzers.pass.kicker_grace", s.kicker_grace(), 0, 5},
      {"analyzers.pass.launch_distance", s.launch_distance(), 0, 2},
      {"analyzers.pass.stop_speed", s.stop_speed(), 0, 5},
      {"analyzers.pass.stop_time", s.stop_time(), 0, 10},
      {"analyzers.pass.min_length", s.min_length(), 0, 5},
      {"analyzers.pass.max_duration", s.max_duration(), 0.1, 60},
      {"analyzers.pass.goal_event_window", s.goal_event_window(), 0, 60},
      {"analyzers.pass.shot_margin", s.shot_margin(), 0, 2},
      {"analyzers.pass.lane_width", s.lane_width(), 0, 3},
      {"analyzers.pass.lane_min_ahead", s.lane_min_ahead(), 0, 5},
      {"analyzers.pass.velocity_window", s.velocity_window(), 0, 1},
      {"analyzers.pass.velocity_min_span", s.velocity_min_span(), 0, 1},
      {"analyzers.pass.turn_min_speed", s.turn_min_speed(), 0, 10},
      {"analyzers.pass.receive_slack", s.receive_slack(), 0, 1},
      {"analyzers.observed.kick_at_once", o.kick_at_once(), 0, 10},
      {"analyzers.observed.contact_distance", o.contact_distance(), 0.05, 0.5},
      {"analyzers.observed.contact_angle_deg", o.contact_angle_deg(), 0, 180},
      {"analyzers.observed.contact_fraction", o.contact_fraction(), 0, 1},
      {"analyzers.observed.move_distance", o.move_distance(), 0, 10},
      {"analyzers.observed.loose_ball_speed", o.loose_ball_speed(), 0, 20},
      {"analyzers.observed.holder_gap", o.holder_gap(), 0, 10},
      {"analyzers.observed.press_radius", o.press_radius(), 0, 2},
      {"analyzers.observed.kick_match_slack", o.kick_match_slack(), 0, 5},
      {"analyzers.observed.await_kick", o.await_kick(), 0, 60},
      {"analyzers.observed.await_pass", o.await_pass(), 0, 600},
      {"analyzers.observed.approach_distance", o.approach_distance(), 0, 2},
      {"analyzers.observed.approach_speed", o.approach_speed(), 0, 20},
      {"analyzers.max_frame_gap", c.max_frame_gap(), 0, 60},
  };
  return check_ranges(checks, source);
}

AnalyzerConfig analyzer_config_from(const config::AnalyzersConfig& c) {
  AnalyzerConfig a;
  const auto& p = c.possession();
  a.possession.near_margin = p.near_margin();
  a.possession.far_margin = p.far_margin();
  a.possession.hold_time = p.hold_time();
  a.possession.release_time = p.release_time();
  a.possession.max_ball_height = p.max_ball_height();
  a.possession.robot_radius = p.robot_radius();
  a.possession.ball_radius = p.ball_radius();
  a.possession.steal_time = p.steal_time();
  a.possession.steal_tolerance = p.steal_tolerance();
  const auto& k = c.kick();
  a.kick.window = k.window();
  a.kick.speed_window = k.speed_window();
  a.kick.start_radius = k.start_radius();
  a.kick.end_radius = k.end_radius();
  a.kick.min_speed = k.min_speed();
  a.kick.recede_tolerance = k.recede_tolerance();
  a.kick.chip_height = k.chip_height();
  a.kick.min_ahead = k.min_ahead();
  a.kick.lateral = k.lateral();
  a.kick.lateral_per_m = k.lateral_per_m();
  a.kick.min_separation = k.min_separation();
  a.kick.rebound_margin = k.rebound_margin();
  a.kick.arrival_window = k.arrival_window();
  a.kick.replay_margin = k.replay_margin();
  const auto& s = c.pass();
  a.pass.receive_radius = s.receive_radius();
  a.pass.receive_slowdown = s.receive_slowdown();
  a.pass.receive_turn = s.receive_turn_deg() * kRadiansPerDegree;
  a.pass.kicker_grace = s.kicker_grace();
  a.pass.launch_distance = s.launch_distance();
  a.pass.stop_speed = s.stop_speed();
  a.pass.stop_time = s.stop_time();
  a.pass.min_length = s.min_length();
  a.pass.max_duration = s.max_duration();
  a.pass.goal_event_window = s.goal_event_window();
  a.pass.shot_margin = s.shot_margin();
  a.pass.lane_width = s.lane_width();
  a.pass.lane_min_ahead = s.lane_min_ahead();
  a.pass.velocity_window = s.velocity_window();
  a.pass.velocity_min_span = s.velocity_min_span();
  a.pass.turn_min_speed = s.turn_min_speed();
  a.pass.receive_slack = s.receive_slack();
  const auto& o = c.observed();
  a.observed.kick_at_once = o.kick_at_once();
  a.observed.contact_distance = o.contact_distance();
  a.observed.contact_angle = o.contact_angle_deg() * kRadiansPerDegree;
  a.observed.contact_fraction = o.contact_fraction();
  a.observed.move_distance = o.move_distance();
  a.observed.loose_ball_speed = o.loose_ball_speed();
  a.observed.holder_gap = o.holder_gap();
  a.observed.press_radius = o.press_radius();
  a.observed.kick_match_slack = o.kick_match_slack();
  a.observed.await_kick = o.await_kick();
  a.observed.await_pass = o.await_pass();
  a.observed.approach_distance = o.approach_distance();
  a.observed.approach_speed = o.approach_speed();
  a.only_running_play = c.only_running_play();
  a.max_frame_gap = c.max_frame_gap();
  return a;
}

}  // namespace skillscope::analyzers
