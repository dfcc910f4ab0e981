// Everything the field view draws for one frame: the frame, its SDA decision, the ball's
// recent trail and the passes of the last seconds. A value type the GUI paints.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "analyzers/events.h"
#include "analyzers/replay/replay_session.h"
#include "core/skills/decision_run.h"
#include "core/world/world_frame.h"

namespace skillscope::replay {

struct TrailPoint {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  double age = 0;  // s before the frame
};

struct RecentPass {
  analyzers::PassEvent pass;
  double age = 0;  // s since the kick
};

struct FrameView {
  std::size_t index = 0;
  double t = 0;  // s since the log's first record
  world::WorldFrame frame;
  std::optional<skills::DecisionRow> decision;
  // The variant view's config B on this frame (VariantRun::decision); the GUI fills it.
  std::optional<skills::DecisionRow> variant_decision;
  std::vector<TrailPoint> trail;   // oldest first
  std::vector<RecentPass> passes;  // kicked within the pass window, ended by now
};

struct FrameViewOptions {
  double trail_s = 1.0;   // ball trail length
  double passes_s = 4.0;  // how long a pass arrow stays
};

// The view of frame i; false past the end of what is indexed.
bool frame_view(const ReplaySession& session, std::size_t i, FrameView& out,
                const FrameViewOptions& options = {});

}  // namespace skillscope::replay
