// What a camera frame may not hold, checked before the fusion sees it: a detection whose
// position (or heading, or height) is not a finite number, or a robot id outside the
// league's 0-15, is dropped; the same team and id twice in one camera frame is reported
// (the robot tracker keeps the detection consistent with the track). The frame itself is
// kept, minus what was dropped: nothing is invented in its place.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/world/vision_types.h"

namespace skillscope::world {

// The largest robot id the league's rules allow.
inline constexpr std::uint32_t kMaxRobotId = 15;

struct DetectionCheck {
  std::uint64_t dropped = 0;        // detections removed from the frame
  std::uint64_t duplicate_ids = 0;  // (team, id) seen again in the same frame
  bool frame_dropped = false;       // its capture time is not finite: nothing to fuse
};

// Checks and cleans `frame` in place; `warn` gets one message per problem, naming the
// camera, the frame number and what was wrong.
DetectionCheck check_detections(CameraFrame& frame,
                                const std::function<void(const std::string&)>& warn);

}  // namespace skillscope::world
