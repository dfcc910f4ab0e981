// How a log becomes WorldFrames: our fusion of raw vision or a tracker's frames, and tunables.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "core/world/field_geometry.h"
#include "core/world/fusion_config.h"

namespace skillscope::world {

enum class WorldSource { kFused, kTracked };

struct WorldOptions {
  WorldSource source = WorldSource::kFused;
  // kTracked: the tracker whose source_name or uuid equals this; empty takes the first
  // tracker that appears in the log.
  std::string tracker_source;
  FusionConfig fusion = default_fusion_config();
  // The field until a geometry packet arrives. nullopt: division_a_2015() for logs whose
  // vision is legacy (type 2), division_a() otherwise.
  std::optional<FieldGeometry> default_field;
  // Receives every problem (damaged records, duplicates, resets); never aborts the stream.
  std::function<void(const Error&)> on_problem;
  // Frames whose receive time lies outside [from, to] seconds after the first record are
  // not returned (the fusion still runs over the earlier records).
  double from_s = 0;
  std::optional<double> to_s;
};

// Parses the CLI spelling "fused", "tracked" or "tracked:SOURCE" into options.source and
// options.tracker_source.
Status parse_world_source(std::string_view text, WorldOptions& options);

}  // namespace skillscope::world
