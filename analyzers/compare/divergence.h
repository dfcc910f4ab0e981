// Two skill variants' decisions on the same frames side by side: agreement, the confusion
// matrix of chosen skills, the Algorithm 1 branches that changed, and the divergent spans
// (docs/compare.md).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/common/time.h"
#include "core/skills/decision_run.h"
#include "core/skills/sda.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers {

// The part of a skill's command two variants are compared on (skills::SkillCommand without
// its path).
struct CommandSummary {
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // m
  double angle = 0;                                  // rad
  bool dribbler = false;
  std::optional<double> kick_speed;         // m/s
  std::optional<Eigen::Vector2d> velocity;  // m/s
  std::optional<double> angular_velocity;   // rad/s
};

// How far two commands of the same skill may lie apart and still agree (docs/compare.md,
// "Divergence in commands"): target 5 cm, heading 0.1 rad, prescribed velocity 0.1 m/s and
// angular velocity 0.2 rad/s, kick speed 0.1 m/s; the dribbler on or off, a kick or none,
// a prescribed motion or none must be the same.
struct CommandTolerance {
  double target = 0.05, angle = 0.1, velocity = 0.1, angular_velocity = 0.2, kick_speed = 0.1;
};
bool commands_differ(const CommandSummary& a, const CommandSummary& b, const CommandTolerance& t);

// What a variant decided on one frame, and (when the comparison runs the skills) the
// skill's command.
struct VariantDecision {
  std::uint64_t frame_index = 0;
  Timestamp time;
  double t_rel = 0;  // s, as DecisionRow::t_rel
  world::TeamColor team = world::TeamColor::kYellow;
  std::uint32_t robot = 0;
  skills::Skill skill = skills::Skill::kAlignNonDribbling;
  skills::SdaBranch branch = skills::SdaBranch::kNoThreat;
  bool restricted = false;  // a config rule replaced Algorithm 1's skill
  double e = 0;             // E(pt)
  bool aligned = false;     // A, eq. (1)
  bool threat = false;      // P, eq. (2)
  double d_rho = 0;
  std::optional<double> d_t;  // nullopt: no opponent on the field
  std::optional<CommandSummary> command;
};

// `with_command`: the row's skill command was computed (DecisionRunOptions::commands).
VariantDecision to_variant_decision(const skills::DecisionRow& row, bool with_command = false);

// Rows of the confusion matrix and its columns: the four skills, then "no decision" (the
// variant found no carrier or no target on that frame).
inline constexpr std::size_t kChoiceCount = 5;
inline constexpr std::size_t kNoChoice = 4;
std::size_t choice_index(const std::optional<skills::Skill>& s);
const char* choice_name(std::size_t index);  // "K", "AnotD", "DR", "DM", "none"

// Consecutive frames of one carrier where the two variants chose differently, or chose the
// same skill with commands that differ beyond the tolerance (`command`: on every frame of
// the span only the commands differed).
struct DivergentSpan {
  world::TeamColor team = world::TeamColor::kYellow;
  std::uint32_t robot = 0;
  std::uint64_t first_frame = 0, last_frame = 0, frames = 0;
  Timestamp start, end;
  double t_start = 0, t_end = 0;  // s, as VariantDecision::t_rel
  bool command = false;
  // Each side's decision on the span's first frame (nullopt: that side had none).
  std::optional<VariantDecision> baseline, variant;
  double duration() const { return t_end - t_start; }
};

struct DecisionComparison {
  std::uint64_t carrier_frames = 0;  // (frame, carrier) with a decision of either side
  std::uint64_t both_frames = 0;     // with a decision of both
  std::uint64_t agree_frames = 0;    // the same skill on both
  std::uint64_t command_frames = 0;  // of those, commands that differ beyond the tolerance
  // Frames where a config rule (kick_only, dribble_offensive_half_only) replaced Algorithm
  // 1's skill, on each side.
  std::uint64_t baseline_restricted = 0, variant_restricted = 0;
  // [baseline choice][variant choice], choice_index order.
  std::array<std::array<std::uint64_t, kChoiceCount>, kChoiceCount> confusion{};
  // [baseline branch][variant branch] over both_frames, SdaBranch order.
  std::array<std::array<std::uint64_t, 4>, 4> branches{};
  std::vector<DivergentSpan> spans;  // longest first

  // agree_frames / carrier_frames; 1 when there were none.
  double agreement() const;
  // Adds another log's counts and spans (the spans stay longest first).
  void add(const DecisionComparison& other);
};

// Both inputs in frame order, as run_decisions emits them. A span closes at a frame of its
// carrier where the two agree, or when the next divergent frame is more than merge_gap_s
// later. With `commands`, a frame where both chose the same skill and both carry commands
// that differ beyond it is divergent too (a command span; it still counts as agreeing in
// the choices' agreement and confusion).
DecisionComparison compare_decisions(const std::vector<VariantDecision>& baseline,
                                     const std::vector<VariantDecision>& variant,
                                     double merge_gap_s,
                                     std::optional<CommandTolerance> commands = std::nullopt);

// The plain entry point for a caller with frames in memory (the GUI's variant view): both
// configs decide on `frames` through run_decisions with planner targets, then compare.
DecisionComparison compare_frames(const std::vector<world::WorldFrame>& frames,
                                  const skills::SkillsConfig& baseline,
                                  const skills::SkillsConfig& variant, double merge_gap_s,
                                  std::optional<world::TeamColor> team = std::nullopt);

// Every decision of one config on `frames` (planner targets), in frame order.
std::vector<VariantDecision> decide_frames(const std::vector<world::WorldFrame>& frames,
                                           const skills::SkillsConfig& cfg,
                                           std::optional<world::TeamColor> team = std::nullopt);

}  // namespace skillscope::analyzers
