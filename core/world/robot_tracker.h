// One filtered track per robot (team, id): position, velocity, heading and turn rate.
#pragma once

#include <bit>
#include <cstdint>
#include <map>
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
  void clear();
  std::size_t size() const {
    return static_cast<std::size_t>(std::popcount(live_)) + others_.size();
  }

 private:
  // SSL-Vision robot ids are 0-15: those tracks live in a table indexed by (team, id),
  // found without a search; larger ids (only in odd logs) go to a map.
  static constexpr std::uint32_t kTableIds = 16;
  using Key = std::pair<int, std::uint32_t>;
  struct Track {
    PlanarVelocityFilter pos;
    AngleFilter heading;
    bool has_heading = false;
    double last_update = 0;
    int updates = 0;
    std::optional<Eigen::Vector2d> outlier_pos;  // last rejected detection
    double outlier_time = 0;
    // Bookkeeping of the packet being applied (valid while stamp == packet serial).
    std::uint64_t stamp = 0;
    std::uint32_t first = 0;  // index of the track's first detection in the packet
    bool several = false;     // more than one detection with this id in the packet
    bool added = false;       // opened by this packet
  };

  // Any packet: large ids, or several detections with one id.
  void update_general(const CameraFrame& frame);
  void start(Track& track, const RobotDetection& d, double t) const;
  void predict(Track& track, double t) const;
  void apply(Track& track, const RobotDetection& d, double t);
  void associate(Track& track, const RobotDetection& d, double t);
  // The track of (team, id), opened (not yet started) when there is none.
  Track& find_or_add(TeamColor team, std::uint32_t id, bool& added);
  [[gnu::noinline]] Track& find_or_add_other(TeamColor team, std::uint32_t id, bool& added);
  void push_state(TeamColor team, std::uint32_t id, const Track& track, double t,
                  double cycle_start, std::vector<RobotState>& out) const;

  const FusionConfig& cfg_;
  Track table_[2 * kTableIds];
  // Bit team * kTableIds + id set for each live table slot: the bits in order are the
  // tracks sorted by (team, id).
  std::uint32_t live_ = 0;
  static_assert(2 * kTableIds <= 32);
  std::map<Key, Track> others_;
  std::uint64_t serial_ = 0;   // packets applied
  std::vector<Track*> slots_;  // per detection of the packet being applied
};

}  // namespace skillscope::world
