#include "core/world/detection_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace skillscope::world {
namespace {

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

DetectionCheck check_detections(CameraFrame& frame,
                                const std::function<void(const std::string&)>& warn) {
  DetectionCheck out;
  char buf[200];
  const auto say = [&](const char* what) {
    std::snprintf(buf, sizeof buf, "camera %u frame %u: %s", frame.camera_id, frame.frame_number,
                  what);
    warn(buf);
  };
  if (!std::isfinite(frame.t_capture) || !std::isfinite(frame.t_sent)) {
    say("t_capture or t_sent is not a finite number; frame dropped");
    out.frame_dropped = true;
    return out;
  }
  const auto bad_ball = [&](const BallDetection& b) {
    if (finite(b.pos) && (!b.z || std::isfinite(*b.z))) return false;
    say("a ball detection with a position that is not a finite number; dropped");
    ++out.dropped;
    return true;
  };
  frame.balls.erase(std::remove_if(frame.balls.begin(), frame.balls.end(), bad_ball),
                    frame.balls.end());
  const auto bad_robot = [&](const RobotDetection& r) {
    char what[120];
    if (!finite(r.pos) || (r.heading && !std::isfinite(*r.heading))) {
      std::snprintf(what, sizeof what,
                    "%s robot %u: position or orientation is not a finite number; dropped",
                    team_name(r.team), r.id);
    } else if (r.has_id && r.id > kMaxRobotId) {
      std::snprintf(what, sizeof what, "%s robot id %u is above %u; dropped", team_name(r.team),
                    r.id, kMaxRobotId);
    } else {
      return false;
    }
    say(what);
    ++out.dropped;
    return true;
  };
  frame.robots.erase(std::remove_if(frame.robots.begin(), frame.robots.end(), bad_robot),
                     frame.robots.end());
  // Ids are 0-15 now: a bit per (team, id) finds a repeat in one pass.
  std::uint32_t seen[2] = {0, 0};
  for (const RobotDetection& r : frame.robots) {
    if (!r.has_id) continue;
    std::uint32_t& bits = seen[r.team == TeamColor::kBlue ? 1 : 0];
    const std::uint32_t bit = 1u << r.id;
    if (bits & bit) {
      char what[120];
      std::snprintf(what, sizeof what,
                    "%s robot %u is detected twice; the one consistent with its track is kept",
                    team_name(r.team), r.id);
      say(what);
      ++out.duplicate_ids;
    }
    bits |= bit;
  }
  return out;
}

}  // namespace skillscope::world
