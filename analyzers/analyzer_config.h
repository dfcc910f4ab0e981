// Thresholds of the analyzers, with documented defaults (docs/analyzers.md says why).
#pragma once

namespace skillscope::analyzers {

struct PossessionConfig {
  // Field-notes method (CMDragons 2015 TDP): near within robot + ball radius + 40 mm,
  // far beyond + 80 mm; a team holds once near for 0.1 s while the other is not.
  double near_margin = 0.04;     // m beyond robot_radius + ball_radius
  double far_margin = 0.08;      // m
  double hold_time = 0.1;        // s near, alone, before possession is granted
  double release_time = 1.5;     // s both far (and no pass in flight) before nobody holds
  double max_ball_height = 0.12; // m; a ball above this cannot change possession
  double robot_radius = 0.09;
  double ball_radius = 0.0215;
  // Paper, section 4.2: a steal is an opponent keeping the ball within robot radius +
  // ball radius for at least 1 s; vision noise gets a small tolerance.
  double steal_time = 1.0;
  double steal_tolerance = 0.015;
};

struct KickConfig {
  // Windowed detector after the TIGERs method (field notes): the ball starts near the
  // robot, then moves away every frame, fast, along the robot's heading.
  // Windows are in seconds, not frames, so that the fused frame rate does not matter.
  double window = 0.083;         // s after the candidate contact (5 frames at 60 Hz)
  double speed_window = 0.2;     // s over which the kick speed is taken (its maximum)
  double start_radius = 0.13;    // m, centre to ball at the contact frame
  double end_radius = 0.16;      // m, ball beyond this at the window's end
  double min_speed = 0.6;        // m/s, mean ball speed over the window
  double recede_tolerance = 0.005;  // m the distance to the robot may shrink (noise)
  double chip_height = 0.05;     // m; a ball seen higher in the window is a chip
  double min_ahead = 0.07;       // m, ball ahead of the robot at the window's end
  double lateral = 0.04;         // m, sideways tolerance at the robot
  double lateral_per_m = 0.27;   // extra sideways tolerance per metre ahead (about 15 deg)
  double min_separation = 0.1;   // s between two kicks
  // A kick sends the ball off faster than it came in (measured over the arrival window
  // before the contact); a ball that leaves slower bounced off the robot.
  double rebound_margin = 0.3;   // m/s
  double arrival_window = 0.1;   // s before the contact over which the arrival is measured
  double replay_margin = 0.1;    // s of frames kept beyond speed_window for a late-found kick
};

struct PassConfig {
  double receive_radius = 0.15;  // m, centre to ball: a robot may have got the ball...
  double receive_slowdown = 0.6; // ...confirmed when the ball's speed falls below this share
  double receive_turn = 0.5235987755982988;  // ...or its direction turns more than this (30 deg)
  double kicker_grace = 0.4;     // s during which the kicker itself does not count
  double launch_distance = 0.1;  // m the ball travels from the kick point before anyone can receive it
  double stop_speed = 0.1;       // m/s; below it for stop_time the pass is over
  double stop_time = 0.3;
  double min_length = 0.3;       // m; shorter passes are touches
  double max_duration = 6.0;     // s; a pass still unresolved then ends as "other"
  double goal_event_window = 3.0;  // s to wait for a referee goal event after a goal
  double shot_margin = 0.1;      // m beyond each goal post still counted as on goal
  double lane_width = 0.3;       // m either side of a kick line where a teammate receives
  double lane_min_ahead = 0.3;   // m ahead of the kicker a teammate on the lane stands
  double velocity_window = 0.05;    // s of ball positions for the reception velocity
  double velocity_min_span = 0.03;  // s: the shortest span used (the fused velocity before)
  double turn_min_speed = 0.2;   // m/s in and out for the turn test
  double receive_slack = 0.05;   // m beyond receive_radius the candidate still receives
};

struct ObservedSkillConfig {
  double kick_at_once = 0.3;       // s from gaining the ball to the kick: K
  double contact_distance = 0.115; // m centre to ball with the ball ahead: on the dribbler
  double contact_angle = 0.7853981633974483;  // rad (45 deg) either side of the heading
  double contact_fraction = 0.6;   // share of the episode in contact to count as dribbling
  double move_distance = 0.3;      // m of ball displacement that makes dribbling D_M
  // A ball off the dribbler and faster than this is loose (rolling, being chased): the
  // maneuver, and the clock of K, start once the robot controls the ball.
  double loose_ball_speed = 0.3;   // m/s
  double holder_gap = 0.1;         // s nobody may hold the ball before the holder's episode ends
  // An opponent whose centre is this close to the holder's centre or to the ball pushes
  // them; the ball's travel meanwhile is not the holder's (D_M's displacement).
  double press_radius = 0.2;       // m
  double kick_match_slack = 0.3;   // s around an episode its kick may be reported
  double await_kick = 0.5;         // s a closed episode waits for its kick
  double await_pass = 10.0;        // s a kicked episode waits for its pass's outcome
  // With nobody holding the ball, a robot this close to a ball moving slower than
  // approach_speed relative to it is going for it (A-not-D): its episode opens.
  double approach_distance = 0.25;  // m
  double approach_speed = 0.5;      // m/s
};

struct AnalyzerConfig {
  PossessionConfig possession;
  KickConfig kick;
  PassConfig pass;
  ObservedSkillConfig observed;
  bool only_running_play = true;  // count only while the referee says play is running
  double max_frame_gap = 1.0;     // s; longer gaps between frames are not counted as time
};

}  // namespace skillscope::analyzers
