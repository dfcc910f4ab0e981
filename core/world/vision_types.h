// Raw detections of one camera frame, and tracker output, in SI units (no protobuf types).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/time.h"
#include "core/world/world_frame.h"

namespace skillscope::world {

struct BallDetection {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();  // m
  std::optional<double> z;                        // m, when the camera reports one
  double confidence = 0;
};

struct RobotDetection {
  TeamColor team = TeamColor::kYellow;
  std::uint32_t id = 0;
  bool has_id = true;
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();  // m
  std::optional<double> heading;                  // rad
  double confidence = 0;
};

// One SSL_DetectionFrame. The container is reused between packets to avoid allocations.
struct CameraFrame {
  std::uint32_t camera_id = 0;
  std::uint32_t frame_number = 0;
  double t_capture = 0;  // s, the camera's clock (filter time)
  double t_sent = 0;
  Timestamp received;        // log record time
  std::uint64_t offset = 0;  // byte offset of the log record, for error messages
  std::vector<BallDetection> balls;
  std::vector<RobotDetection> robots;  // both teams
};

// One TrackedFrame of one tracker source.
struct TrackedSnapshot {
  std::string uuid, source_name;
  std::uint32_t frame_number = 0;
  double timestamp = 0;  // s
  std::optional<BallState> ball;
  std::vector<RobotState> robots;  // sorted by (team, id)
};

}  // namespace skillscope::world
