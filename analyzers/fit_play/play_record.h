// What fitting a team's play needs from each frame of a log, kept compactly while the
// analyzers run over it (LogAnalysisOptions::on_frame): robots, ball and referee state.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/world/world_frame.h"

namespace skillscope::analyzers::fit_play {

struct RecordedRobot {
  world::TeamColor team = world::TeamColor::kYellow;
  std::uint32_t id = 0;
  float x = 0, y = 0, vx = 0, vy = 0;  // m, m/s
};

struct RecordedFrame {
  double t = 0;  // s since the first recorded frame (receiver clock)
  std::uint32_t segment = 0;
  bool running = false;  // the referee has the ball in play
  world::Command command = world::Command::kHalt;
  double command_t = 0;  // s, when the current command was given (same clock as t)
  bool has_ball = false;
  float bx = 0, by = 0;  // m
  std::uint32_t yellow_keeper = 0, blue_keeper = 0;
  std::optional<bool> blue_on_positive_half;
  std::uint32_t first_robot = 0, robot_count = 0;  // into PlayRecord::robots
};

// Every frame of one log in order. A one-hour log at 60 Hz with 12 robots takes about
// 30 MB.
class PlayRecord {
 public:
  void on_frame(const world::WorldFrame& f);

  const std::vector<RecordedFrame>& frames() const { return frames_; }
  const RecordedRobot* robots_of(const RecordedFrame& f) const {
    return robots_.data() + f.first_robot;
  }
  // Receiver time of frame time 0.
  std::optional<Timestamp> origin() const { return origin_; }
  // m, the field's length (its goals at +-length/2) as the log gave it.
  double field_length() const { return field_length_; }
  // Frame time of a receiver timestamp.
  double seconds(Timestamp t) const;
  // The first frame at or after frame time `t` (frames().size() when none).
  std::size_t index_at(double t) const;

 private:
  std::vector<RecordedFrame> frames_;
  std::vector<RecordedRobot> robots_;
  std::optional<Timestamp> origin_;
  double field_length_ = 0;
};

}  // namespace skillscope::analyzers::fit_play
