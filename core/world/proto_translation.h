// The only place where protobuf messages (mm, us) become domain types (m, s, Timestamp).
#pragma once

#include <optional>

#include "core/world/field_geometry.h"
#include "core/world/referee_state.h"
#include "core/world/vision_types.h"

class SSL_DetectionFrame;
class SSL_GeometryFieldSize;
class Referee;
class TrackedFrame;
class TrackerWrapperPacket;
namespace RoboCup2014Legacy::Geometry {
class SSL_GeometryFieldSize;
}

namespace skillscope::world {

// Fills `out` (clearing it first); detections below min_confidence are left out.
void translate_detection(const SSL_DetectionFrame& in, double min_confidence, CameraFrame& out);

// Current geometry: sizes from the fields when set, else from named field lines/arcs
// (penalty stretches, quarter-circle arcs), else the defaults of the matching division.
FieldGeometry translate_geometry(const SSL_GeometryFieldSize& in);
// Legacy (type 2) geometry: quarter-circle defence areas from defense_radius/_stretch.
FieldGeometry translate_legacy_geometry(
    const RoboCup2014Legacy::Geometry::SSL_GeometryFieldSize& in);

// A referee message as plain values; game events in it are all listed (new or not).
struct RefereeMessage {
  Stage stage = Stage::kNormalFirstHalfPre;
  Command command = Command::kHalt;
  std::uint32_t command_counter = 0;
  Timestamp command_timestamp;  // the controller's clock
  Timestamp packet_timestamp;
  std::optional<std::int64_t> stage_time_left_us;
  std::optional<Command> next_command;
  TeamInfo yellow, blue;
  std::optional<bool> blue_on_positive_half;
  std::optional<Eigen::Vector2d> designated_position;  // m
  std::vector<GameEventInfo> events;                   // `received` left unset
};
RefereeMessage translate_referee(const Referee& in);

// A wire time in microseconds since the epoch (uint64, e.g. Referee.command_timestamp) as
// a Timestamp; values beyond INT64_MAX ns (about year 2262) saturate at INT64_MAX.
Timestamp timestamp_from_us(std::uint64_t us);

// A tracker frame; robots sorted by (team, id), the ball is the most visible one.
TrackedSnapshot translate_tracked(const TrackerWrapperPacket& in);

}  // namespace skillscope::world
