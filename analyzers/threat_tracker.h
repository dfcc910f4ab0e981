// The possession threat P (eq. (2)) on every frame for each team's carrier (the robot the
// SDA runs for, core/skills/ball_carrier.h), gathered
// into threat episodes; optionally the SDA decision on every such frame.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "analyzers/events.h"
#include "analyzers/store/run_writer.h"
#include "core/skills/ball_carrier.h"
#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers {

class ThreatTracker {
 public:
  // With `record_decisions`, every carrier frame also gets an SDA decision row (planner
  // target), for the per-frame table the GUI reads.
  ThreatTracker(const skills::SkillsConfig& cfg, bool record_decisions)
      : cfg_(cfg), record_(record_decisions), carriers_(cfg) {}

  void update(const world::WorldFrame& frame);
  void finish();

  std::vector<ThreatEpisode>& episodes() { return done_; }
  std::vector<store::FrameDecisionRow>& decisions() { return rows_; }

 private:
  struct Open {
    ThreatEpisode ep;
  };
  skills::SkillsConfig cfg_;
  bool record_;
  skills::CarrierTracker carriers_;
  std::array<std::optional<Open>, 2> open_;  // per team
  std::vector<ThreatEpisode> done_;
  std::vector<store::FrameDecisionRow> rows_;
};

}  // namespace skillscope::analyzers
