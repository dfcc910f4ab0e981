// Replays the SDA and the chosen skill for each team's carrier (ball_carrier.h) on every
// frame of a stream: the engine behind `skillscope decisions`.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "core/common/time.h"
#include "core/skills/ball_carrier.h"
#include "core/skills/sda.h"
#include "core/skills/skill.h"
#include "core/skills/skills_config.h"
#include "core/skills/target.h"
#include "core/world/world_frame.h"

namespace skillscope::skills {

// Frames in production order; writes the next into `out` and returns false at the end.
using FrameSource = std::function<bool(world::WorldFrame& out)>;

struct DecisionRow {
  std::uint64_t frame_index = 0;
  Timestamp time;
  double t_rel = 0;  // s since the origin (DecisionRunOptions::origin)
  world::TeamColor team = world::TeamColor::kYellow;
  std::uint32_t robot = 0;
  CarrierClaim claim = CarrierClaim::kHolds;  // holds the ball or approaches it
  Decision decision;
  SkillCommand command;
};

struct DecisionRunOptions {
  std::optional<world::TeamColor> team;  // nullopt: both
  std::optional<double> from_s, to_s;    // window on t_rel, inclusive
  unsigned jobs = 1;
  // True: each frame is decided as soon as it is read and its rows handed over at once (a
  // live feed), on the calling thread; `jobs` is not used. The rows are the same.
  bool streaming = false;
  // false: decisions only, the skills are not run (DecisionRow::command stays empty): what
  // `skillscope compare` needs.
  bool commands = true;
  // The origin of t_rel, asked once the first frame is read (a log's first record time);
  // unset: the first frame's time.
  std::function<Timestamp(const world::WorldFrame& first)> origin;
};

struct DecisionRunStats {
  std::uint64_t frames = 0;  // frames read
  std::uint64_t carrier_frames =
      0;                   // (frame, team) pairs with a carrier of a selected team, in the window
  std::uint64_t rows = 0;  // with a target as well
};

// Calls `sink` for every decision in frame order (yellow before blue within a frame).
// Frames are cut into chunks of chunk_frames by frame index; each chunk starts with fresh
// SkillStates (the D_M waypoint cache) and a fresh CarrierTracker, and every random draw is seeded
// from (seed, frame index, robot), so the output is the same for any `jobs` and for any window.
// `targets` is called from several threads when jobs > 1 and must be safe for concurrent const
// calls.
DecisionRunStats run_decisions(const FrameSource& source, const TargetProvider& targets,
                               const SkillsConfig& cfg, const DecisionRunOptions& options,
                               const std::function<void(const DecisionRow&)>& sink);

}  // namespace skillscope::skills
