// One filtered track per robot (team, id): position, velocity, heading and turn rate.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "core/world/fusion_config.h"
#include "core/world/kalman_filters.h"
#include "core/world/vision_types.h"

namespace skillscope::world {

class RobotTracker {
 public:
  explicit RobotTracker(const FusionConfig& config) : cfg_(config) {}

  // Applies the robot detections of one camera frame at its t_capture.
  void update(const CameraFrame& frame);
  // Drops tracks without a detection for robot_lost_timeout_s before t.
  void prune(double t);
  // Confirmed tracks predicted to t, sorted by (team, id); `seen` when a detection came at
  // or after cycle_start. Replaces the contents of `out`.
  void states(double t, double cycle_start, std::vector<RobotState>& out) const;
  void clear() { tracks_.clear(); }
  std::size_t size() const { return tracks_.size(); }

 private:
  using Key = std::pair<int, std::uint32_t>;
  struct Track {
    PlanarVelocityFilter pos;
    AngleFilter heading;
    bool has_heading = false;
    double last_update = 0;
    int updates = 0;
    std::optional<Eigen::Vector2d> outlier_pos;  // last rejected detection
    double outlier_time = 0;
  };

  void start(Track& track, const RobotDetection& d, double t) const;
  void predict(Track& track, double t) const;
  void apply(Track& track, const RobotDetection& d, double t);

  const FusionConfig& cfg_;
  // A flat map sorted by key: a match has at most a few dozen robots, and lookups run for
  // every detection.
  std::vector<std::pair<Key, Track>> tracks_;
  Track& find_or_add(const Key& key, bool& added);
  std::vector<std::pair<Key, const RobotDetection*>> scratch_;
};

}  // namespace skillscope::world
