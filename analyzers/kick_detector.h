// Kick detection over fused frames: the ball starts at a robot, then recedes fast along
// its heading (the TIGERs windowed method of the field notes, with windows in seconds).
#pragma once

#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/events.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers {

class KickDetector {
 public:
  explicit KickDetector(const KickConfig& config) : cfg_(config) {}

  // Feeds one frame; kicks come out `speed_window` seconds after their contact frame.
  void update(const world::WorldFrame& frame);
  // Evaluates the frames still buffered (end of the log).
  void flush();
  std::vector<KickEvent> take_kicks() { return std::exchange(kicks_, {}); }
  // Frames held for evaluation: bounded by the windows, also when time goes back.
  std::size_t buffered_samples() const { return buf_.size() + past_.size(); }

 private:
  struct Sample {
    Timestamp time;
    double t_capture = 0;
    bool has_ball = false;
    Eigen::Vector2d ball = Eigen::Vector2d::Zero();
    double ball_z = 0;
    double ball_speed = 0;          // fused
    std::optional<RobotRef> robot;  // closest to the ball
    Eigen::Vector2d robot_pos = Eigen::Vector2d::Zero();
    double robot_heading = 0;
    bool robot_heading_known = true;  // false: the log gave no orientation
    double robot_distance = 0;
    bool running = false;
    std::vector<std::pair<RobotRef, Eigen::Vector2d>> robots;  // every robot's position
  };
  void evaluate_front();
  void pop_front();
  // The ball's velocity as it arrived at the contact sample `k` (from its positions over
  // up to arrival_window before it); nullopt without such history.
  std::optional<Eigen::Vector2d> arrival_velocity(const Sample& k) const;

  KickConfig cfg_;
  std::deque<Sample> buf_;
  std::deque<Sample> past_;  // samples before buf_'s front, up to arrival_window old
  std::optional<Timestamp> last_kick_;
  std::vector<KickEvent> kicks_;
};

}  // namespace skillscope::analyzers
