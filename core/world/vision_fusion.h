// Groups camera frames into cycles and runs the ball and robot trackers over each cycle.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/common/result.h"
#include "core/world/ball_tracker.h"
#include "core/world/fusion_config.h"
#include "core/world/robot_tracker.h"
#include "core/world/vision_types.h"

namespace skillscope::world {

// The fused estimate of one camera cycle, predicted to its latest t_capture.
struct FusedStep {
  double t_capture = 0;
  Timestamp time;  // latest receive time among the cycle's packets
  std::optional<BallState> ball;
  std::optional<int> ball_track;   // the ball track it came from (for smoothing)
  std::vector<RobotState> robots;  // sorted by (team, id)
};

struct FusionCounters {
  std::uint64_t camera_frames = 0;
  std::uint64_t duplicates = 0;      // same camera, frame number and t_capture again
  std::uint64_t late = 0;            // older than the last fused step: dropped
  std::uint64_t resets = 0;          // the vision clock jumped back: tracks cleared
  std::uint64_t bad_detections = 0;  // not finite, or a robot id above 15: dropped
  std::uint64_t duplicate_ids = 0;   // a team's id twice in one camera frame
  std::uint64_t bad_frames = 0;      // a capture time that is not finite: dropped
};

class VisionFusion {
 public:
  // `warn` receives duplicates, late frames, resets and bad detections (detection_checks.h;
  // never fatal).
  VisionFusion(FusionConfig config, std::function<void(const CameraFrame&, std::string)> warn);

  // Adds one camera frame. When it belongs to a new cycle, the previous cycle is fused
  // first and returned.
  std::optional<FusedStep> add(const CameraFrame& frame);
  // The same without copies: fill staging(), then call add_staged(); a closed cycle is
  // fused into `out` (true), whose buffers are reused.
  CameraFrame& staging();
  bool add_staged(FusedStep& out);
  // Fuses the open cycle, if any (end of the log), into `out`.
  bool flush(FusedStep& out);
  const FusionCounters& counters() const { return counters_; }
  // The fixed-lag smoother (BallTracker::smooth, forget_before).
  bool smooth_ball(int track, double t, BallState& ball) const {
    return balls_.smooth(track, t, ball);
  }
  void forget_ball_history_before(double t) { balls_.forget_before(t); }
  bool has_open_cycle() const { return cycle_size_ > 0; }

 private:
  // Fuses the open cycle into `step` and empties the cycle.
  void fuse(FusedStep& step);

  FusionConfig cfg_;
  std::function<void(const CameraFrame&, std::string)> warn_;
  RobotTracker robots_;
  BallTracker balls_;
  std::vector<CameraFrame> cycle_;  // pooled: the first cycle_size_ entries are live
  std::size_t cycle_size_ = 0;
  std::vector<std::size_t> order_;
  struct CameraLast {
    std::uint32_t frame_number = 0;
    double t_capture = 0;
  };
  // By camera id; a handful of cameras, so a flat vector searched in order.
  std::vector<std::pair<std::uint32_t, CameraLast>> last_by_camera_;
  std::optional<double> last_fused_t_;
  FusionCounters counters_;
};

}  // namespace skillscope::world
