// Runs every analyzer over a stream of WorldFrames and gathers their events.
#pragma once

#include <optional>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/episode_tracker.h"
#include "analyzers/events.h"
#include "analyzers/field_sides.h"
#include "analyzers/frame_ring.h"
#include "analyzers/kick_detector.h"
#include "analyzers/pass_tracker.h"
#include "analyzers/possession.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers {

struct AnalysisResult {
  std::vector<KickEvent> kicks;
  std::vector<PassEvent> passes;
  std::vector<PossessionChange> possession_changes;
  std::vector<StealEvent> steals;
  std::vector<PossessionEpisode> episodes;
  // Seconds of running play each team held the ball, and in all.
  double yellow_possession_s = 0, blue_possession_s = 0, running_s = 0;
  std::uint64_t frames = 0, running_frames = 0;
  std::uint32_t segments = 1;  // stretches of increasing time analysed apart (new log segments)
};

// Whether a frame counts for the analyses: while the referee says play is running, or
// always when only_running_play is off or the log has had no referee message yet.
bool counts_as_play(const world::WorldFrame& frame, const AnalyzerConfig& cfg);

class MatchAnalyzer {
 public:
  explicit MatchAnalyzer(const AnalyzerConfig& config, EpisodeEvaluator evaluator = {});

  void on_frame(const world::WorldFrame& frame);
  // Ends open passes and episodes; call once after the last frame.
  void finish();
  const AnalysisResult& result() const { return result_; }

 private:
  void collect();
  void stop_play();
  // Ends everything open and restarts the trackers (a new log segment).
  void start_segment(const world::WorldFrame& f);

  AnalyzerConfig cfg_;
  PossessionTracker possession_;
  KickDetector kicks_;
  PassTracker passes_;
  EpisodeTracker episodes_;
  FieldSides sides_;
  FrameRing recent_;  // for replaying a kick's first frames
  AnalysisResult result_;
  std::optional<Timestamp> last_time_;
  bool was_running_ = false;
  bool restart_pending_ = false;  // a kick-off, penalty or free kick is to be taken
  std::optional<std::uint32_t> last_counter_;
  std::uint32_t segment_ = 0;
};

}  // namespace skillscope::analyzers
