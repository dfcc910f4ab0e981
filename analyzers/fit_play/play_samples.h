// The observations a team's play is fitted from, one log at a time: the opponents' spells
// of possession (the analyzers' episodes) as the defending team played them, its robots'
// distances at the opponents' free kicks, and its robots' speeds and accelerations.
#pragma once

#include <optional>
#include <vector>

#include "analyzers/fit_play/play_record.h"
#include "analyzers/match_analyzer.h"

namespace skillscope::analyzers::fit_play {

struct FitOptions {
  // s into a spell before the defenders' places count (they are still getting there).
  double settle = 0.5;
  // m, centre to ball: the holder's opponent this near has gone in for the ball.
  double tackle_reach = 0.18;
  // m, centre to ball: an opponent this near, nearer than any defender, holds the ball
  // (the simulator's holder_distance, whose default starts a spell).
  double holder_distance = 0.2;
  // Motion: s of running play per sample block of one robot, and m it keeps off the ball
  // (carrying the ball caps a robot's speed at the dribbling limit).
  double motion_block = 5.0;
  double motion_ball_clearance = 0.35;
  double accel_window = 0.1;  // s between the two velocities of an acceleration
  int bootstrap = 400;        // resamples for the standard errors and intervals
  std::uint64_t seed = 23;    // of the resampling (fixed: the same output every run)
};

// One spell of the opponents' possession, seen from the defending team.
struct SpellSample {
  double duration = 0;  // s from the spell's start to its end
  // Settled frames before any tackle whose defender stood on the ball's far side from
  // the holder (pressing) or on its goal side (blocking); ambiguous frames vote for none.
  int press_votes = 0, block_votes = 0;
  std::optional<double> distance;  // m, median defender to ball over those frames
  // m, the same over the settled frames where the holder aims at the defenders' goal and
  // the defender stands on that line: pressing or blocking by its distance alone.
  std::optional<double> line_distance;
  std::optional<double> tackle_after;  // s from the spell's start to the defender closing in
  int support_frames = 0;              // supporter frames looked at for marking
  int marking_frames = 0;              // of them, standing between an opponent and the ball
  std::vector<float> mark_distances;   // m, supporter to the opponent it marks
  bool pressed() const { return tackle_after || press_votes > block_votes; }
  bool blocked() const { return !tackle_after && block_votes > press_votes; }
  bool voted() const { return tackle_after || press_votes != block_votes; }
};

struct TeamSamples {
  std::vector<SpellSample> spells;
  std::vector<double> free_kicks;  // m, nearest field robot to the ball as it was played
  std::vector<float> top_speeds;   // m/s, the fastest of each motion block
  std::vector<float> top_accels;   // m/s^2, the largest of each motion block
  int opponent_episodes = 0;       // the opponents' episodes in running play
};

// Adds the samples of `team` (the defending team) in one log to `out`.
void collect_samples(const PlayRecord& record, const AnalysisResult& result, world::TeamColor team,
                     const FitOptions& options, TeamSamples& out);

}  // namespace skillscope::analyzers::fit_play
