// The target pt of the ball carrier: from the planner (best E over teammates and the
// goal) or in hindsight (the actual target of the robot's next kick in the log).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/time.h"
#include "core/skills/geometry.h"
#include "core/skills/pass_evaluation.h"
#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"

namespace skillscope::skills {

enum class TargetKind : std::uint8_t { kPass, kShot, kPoint };
const char* target_kind_name(TargetKind k);

// E(pt) as the planner scored it, kept with the frame it was scored on: decide() takes it
// rather than scoring pt again when it decides on that same frame (the pass and robot
// parts of the config, which E reads, are the planner's).
struct ScoredOn {
  PassEvaluation evaluation;
  std::uint64_t frame_index = 0;
  Timestamp frame_time;
};

struct Target {
  Vec2 point = Vec2::Zero();
  TargetKind kind = TargetKind::kPoint;
  std::optional<std::uint32_t> receiver;          // the teammate of a pass
  std::optional<ScoredOn> scored = std::nullopt;  // set by the planner
};

// Where the ball carrier rho should move the ball in this frame; nullopt when unknown.
class TargetProvider {
 public:
  virtual ~TargetProvider() = default;
  virtual std::optional<Target> target(const world::WorldFrame& frame, const world::RobotState& rho,
                                       const SkillsConfig& cfg) const = 0;
};

// The best E(pt) over every teammate of rho (a pass to its position) and a shot on goal.
// Ties go to the shot, then to the lower robot id.
class PlannerTargets final : public TargetProvider {
 public:
  std::optional<Target> target(const world::WorldFrame& frame, const world::RobotState& rho,
                               const SkillsConfig& cfg) const override;
};

// One kick seen in a log: when, by whom, and where the ball went.
struct KickTarget {
  Timestamp time;
  world::TeamColor team = world::TeamColor::kYellow;
  std::uint32_t robot = 0;
  Vec2 target = Vec2::Zero();
  std::optional<std::uint32_t> receiver;
  bool shot = false;  // aimed at the goal (a shot that missed ends outside the mouth)
};

// The target a kick had, the one hindsight rule of the project: a shot (aimed by E(pt)
// like every shot) when the kick is marked as one or ended in the mouth of the goal rho's
// team attacks, a pass to its receiver when it has one, else the point where it ended.
Target hindsight_target(const world::WorldFrame& frame, const KickTarget& kick);

// The target of the next kick at or after the frame's time, if rho makes it within
// `horizon` (a kick by anyone else first means rho had no target). A kick marked as a shot,
// or whose target lies in the mouth of the goal rho attacks, is a shot; one with a
// receiver a pass.
class HindsightTargets final : public TargetProvider {
 public:
  HindsightTargets(std::vector<KickTarget> kicks, Duration horizon);
  std::optional<Target> target(const world::WorldFrame& frame, const world::RobotState& rho,
                               const SkillsConfig& cfg) const override;

 private:
  std::vector<KickTarget> kicks_;  // sorted by time
  Duration horizon_;
};

}  // namespace skillscope::skills
