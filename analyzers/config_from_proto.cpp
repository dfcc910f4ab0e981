#include "analyzers/config_from_proto.h"

#include <cmath>
#include <vector>

#include "core/common/angles.h"
#include "core/common/declared_ranges.h"
#include "core/common/range_check.h"

namespace skillscope::analyzers {
Status validate_analyzer_config(const config::AnalyzersConfig& c, const std::string& source) {
  if (Status st = check_declared_ranges(c, "analyzers.", source); !st) return st;
  // The bounds that depend on another field; the static ones are declared in the proto.
  const auto& p = c.possession();
  const auto& k = c.kick();
  return check_ranges(
      {
          {"analyzers.possession.far_margin", p.far_margin(), p.near_margin(), 2},
          {"analyzers.kick.speed_window", k.speed_window(), k.window(), 2},
          {"analyzers.kick.end_radius", k.end_radius(), k.start_radius(), 2},
      },
      source);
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
  a.observed.set_distance = o.set_distance();
  a.observed.set_angle = o.set_angle_deg() * kRadiansPerDegree;
  a.observed.rotate_turn = o.rotate_turn_deg() * kRadiansPerDegree;
  a.observed.use_model = o.use_model();
  a.only_running_play = c.only_running_play();
  a.max_frame_gap = c.max_frame_gap();
  a.compare_span_merge_gap = c.compare().span_merge_gap_s();
  return a;
}

const AnalyzerConfig& default_analyzer_config() {
  static const AnalyzerConfig defaults = analyzer_config_from(config::AnalyzersConfig{});
  return defaults;
}

}  // namespace skillscope::analyzers
