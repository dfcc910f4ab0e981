// Ball tracks from all candidate detections; picks the consistent one as the ball.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "core/world/ball_smoother.h"
#include "core/world/fusion_config.h"
#include "core/world/kalman_filters.h"
#include "core/world/vision_types.h"

namespace skillscope::world {

class BallTracker {
 public:
  explicit BallTracker(const FusionConfig& config) : cfg_(config) {}

  // Associates the frame's ball detections with tracks (nearest first, inside a reach
  // that grows with the prediction time), updates them and opens candidates for the rest.
  void update(const CameraFrame& frame);
  // Closes a fused step at t: hides unseen balls under a robot that covers them, drops
  // dead tracks and chooses the ball (docs/world.md). `robots` are the fused robots at t.
  std::optional<BallState> step(double t, double cycle_start,
                                const std::vector<RobotState>& robots);
  // Drops tracks unseen for longer than their timeout before t (step() does it too).
  void prune(double t);
  void clear();
  std::size_t size() const { return tracks_.size(); }
  // The track step() chose, if any.
  std::optional<int> chosen() const { return chosen_; }

  // Fixed-lag smoothing (fusion.ball_smoothing_lag_s > 0; ball_smoother.h): replaces the
  // position and velocity of `ball`, the estimate of track `track` at t, by the smoothed
  // one given every detection so far. False (ball untouched) when the track is gone or has
  // no step at or before t, or smoothing is off.
  bool smooth(int track, double t, BallState& ball) const;
  // Forgets the smoothing history before t (no frame before t will be smoothed again).
  void forget_before(double t);

 private:
  struct Occlusion {
    TeamColor team = TeamColor::kYellow;
    std::uint32_t id = 0;
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // in the robot's frame
  };
  struct Track {
    int id = 0;
    PlanarAccelFilter kf;
    double born = 0;
    Eigen::Vector2d birth_pos = Eigen::Vector2d::Zero();
    bool moved = false;  // has left its birth place: a reflection never does
    double last_update = 0;
    int updates = 0;
    double z = 0;
    std::optional<Occlusion> hidden;
    BallSmoother smoother;  // empty when smoothing is off
    bool confirmed(const FusionConfig& c) const { return updates >= c.ball_confirm_updates; }
  };

  // True when the model alone moved the state (not friction stopping the ball).
  bool predict(Track& track, double t) const;
  // Records the track's step at t for the smoother (when smoothing is on).
  void record(Track& track, double t, const PlanarAccelFilter& predicted, bool linked) const;
  const Track* choose(double t, double cycle_start);

  const FusionConfig& cfg_;
  std::vector<Track> tracks_;  // in creation order
  int next_id_ = 0;
  std::optional<int> chosen_;
  struct Pair {
    double dist;
    std::size_t track, det;
  };
  std::vector<Pair> pairs_;
  std::vector<char> det_used_, track_used_;
  std::vector<Eigen::Vector2d> predicted_;  // per track: mean position at the packet's time
};

}  // namespace skillscope::world
