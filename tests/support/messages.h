// Protobuf messages for tests, in wire units (mm, s, us), with sensible required fields.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_legacy_wrapper.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_tracked.pb.h"

namespace skillscope::testing {

struct BallDet {
  double x_mm = 0, y_mm = 0;
  float confidence = 0.9f;
};
struct RobotDet {
  std::uint32_t id = 0;
  double x_mm = 0, y_mm = 0, orientation = 0;
  float confidence = 0.9f;
};

SSL_DetectionFrame make_detection_frame(std::uint32_t camera, std::uint32_t frame_number,
                                        double t_capture, const std::vector<BallDet>& balls = {},
                                        const std::vector<RobotDet>& yellow = {},
                                        const std::vector<RobotDet>& blue = {});
SSL_WrapperPacket make_vision(const SSL_DetectionFrame& frame);
// A geometry-only packet for a field of the given size (mm).
SSL_WrapperPacket make_geometry(int length_mm = 9000, int width_mm = 6000,
                                int goal_width_mm = 1000);
RoboCup2014Legacy::Wrapper::SSL_WrapperPacket make_legacy_vision(const SSL_DetectionFrame& frame);
RoboCup2014Legacy::Wrapper::SSL_WrapperPacket make_legacy_geometry(int length_mm = 9000,
                                                                   int width_mm = 6000);

Referee make_referee(std::uint64_t packet_us, Referee::Stage stage, Referee::Command command,
                     std::uint32_t command_counter, const std::string& yellow = "Yellow",
                     const std::string& blue = "Blue", std::uint32_t yellow_score = 0,
                     std::uint32_t blue_score = 0);

TrackerWrapperPacket make_tracker(const std::string& uuid, const std::string& source,
                                  std::uint32_t frame_number, double timestamp_s);

}  // namespace skillscope::testing
