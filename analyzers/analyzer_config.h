// Thresholds of the analyzers in SI units (radians), filled from the validated proto config
// (proto/skillscope_analyzers.proto holds the defaults; docs/analyzers.md says why). Default-
// constructed values are zero: use default_analyzer_config() or analyzer_config_from().
#pragma once

namespace skillscope::analyzers {

struct PossessionConfig {
  // Field-notes method (CMDragons 2015 TDP): near within robot + ball radius + 40 mm,
  // far beyond + 80 mm; a team holds once near for 0.1 s while the other is not.
  double near_margin = 0;      // m beyond robot_radius + ball_radius
  double far_margin = 0;       // m
  double hold_time = 0;        // s near, alone, before possession is granted
  double release_time = 0;     // s both far (and no pass in flight) before nobody holds
  double max_ball_height = 0;  // m; a ball above this cannot change possession
  double robot_radius = 0;
  double ball_radius = 0;
  // Paper, section 4.2: a steal is an opponent keeping the ball within robot radius +
  // ball radius for at least 1 s; vision noise gets a small tolerance.
  double steal_time = 0;
  double steal_tolerance = 0;
};

struct KickConfig {
  // Windowed detector after the TIGERs method (field notes): the ball starts near the
  // robot, then moves away every frame, fast, along the robot's heading.
  // Windows are in seconds, not frames, so that the fused frame rate does not matter.
  double window = 0;            // s after the candidate contact (5 frames at 60 Hz)
  double speed_window = 0;      // s over which the kick speed is taken (its maximum)
  double start_radius = 0;      // m, centre to ball at the contact frame
  double end_radius = 0;        // m, ball beyond this at the window's end
  double min_speed = 0;         // m/s, mean ball speed over the window
  double recede_tolerance = 0;  // m the distance to the robot may shrink (noise)
  double chip_height = 0;       // m; a ball seen higher in the window is a chip
  double min_ahead = 0;         // m, ball ahead of the robot at the window's end
  double lateral = 0;           // m, sideways tolerance at the robot
  double lateral_per_m = 0;     // extra sideways tolerance per metre ahead (about 15 deg)
  double min_separation = 0;    // s between two kicks
  // A kick sends the ball off faster than it came in (measured over the arrival window
  // before the contact); a ball that leaves slower bounced off the robot.
  double rebound_margin = 0;  // m/s
  double arrival_window = 0;  // s before the contact over which the arrival is measured
  double replay_margin = 0;   // s of frames kept beyond speed_window for a late-found kick
};

struct PassConfig {
  double receive_radius = 0;    // m, centre to ball: a robot may have got the ball...
  double receive_slowdown = 0;  // ...confirmed when the ball's speed falls below this share
  double receive_turn = 0;      // ...or its direction turns more than this (30 deg)
  double kicker_grace = 0;      // s during which the kicker itself does not count
  double launch_distance =
      0;                  // m the ball travels from the kick point before anyone can receive it
  double stop_speed = 0;  // m/s; below it for stop_time the pass is over
  double stop_time = 0;
  double min_length = 0;         // m; shorter passes are touches
  double max_duration = 0;       // s; a pass still unresolved then ends as "other"
  double goal_event_window = 0;  // s to wait for a referee goal event after a goal
  double shot_margin = 0;        // m beyond each goal post still counted as on goal
  double lane_width = 0;         // m either side of a kick line where a teammate receives
  double lane_min_ahead = 0;     // m ahead of the kicker a teammate on the lane stands
  double velocity_window = 0;    // s of ball positions for the reception velocity
  double velocity_min_span = 0;  // s: the shortest span used (the fused velocity before)
  double turn_min_speed = 0;     // m/s in and out for the turn test
  double receive_slack = 0;      // m beyond receive_radius the candidate still receives
};

struct ObservedSkillConfig {
  double kick_at_once = 0;      // s from gaining the ball to the kick: K
  double contact_distance = 0;  // m centre to ball with the ball ahead: on the dribbler
  double contact_angle = 0;     // rad (45 deg) either side of the heading
  double contact_fraction = 0;  // share of the episode in contact to count as dribbling
  double move_distance = 0;     // m of ball displacement that makes dribbling D_M
  // A ball off the dribbler and faster than this is loose (rolling, being chased): the
  // maneuver, and the clock of K, start once the robot controls the ball.
  double loose_ball_speed = 0;  // m/s
  double holder_gap = 0;        // s nobody may hold the ball before the holder's episode ends
  // An opponent whose centre is this close to the holder's centre or to the ball pushes
  // them; the ball's travel meanwhile is not the holder's (D_M's displacement).
  double press_radius = 0;      // m
  double kick_match_slack = 0;  // s around an episode its kick may be reported
  double await_kick = 0;        // s a closed episode waits for its kick
  double await_pass = 0;        // s a kicked episode waits for its pass's outcome
  // With nobody holding the ball, a robot this close to a ball moving slower than
  // approach_speed relative to it is going for it (A-not-D): its episode opens.
  double approach_distance = 0;  // m
  double approach_speed = 0;     // m/s
  // A robot set (centre within set_distance of the ball, facing within set_angle of its
  // kick heading) from within kick_at_once of taking it until it kicked: K.
  double set_distance = 0;  // m
  double set_angle = 0;     // rad
  // rad turned with the ball on the dribbler that makes an episode dribbling (D_R's turn)
  double rotate_turn = 0;
  bool use_model = true;  // label with the built-in model (else the rules alone)
};

struct AnalyzerConfig {
  PossessionConfig possession;
  KickConfig kick;
  PassConfig pass;
  ObservedSkillConfig observed;
  bool only_running_play = false;     // count only while the referee says play is running
  double max_frame_gap = 0;           // s; longer gaps between frames are not counted as time
  double compare_span_merge_gap = 0;  // s; `skillscope compare`'s divergent spans
};

// The proto's defaults (analyzer_config_from of an empty message), built once.
const AnalyzerConfig& default_analyzer_config();

}  // namespace skillscope::analyzers
