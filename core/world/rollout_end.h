// How a counterfactual rollout of `skillscope compare --rollouts` ended: the one list, shared
// by the simulator that plays the rollouts and the analyzers that report and store them
// (docs/compare.md), with one spelling.
#pragma once

#include <optional>
#include <string_view>

namespace skillscope::world {

// kCompleted: a pass of the carrier's team reached a teammate; kKept: at the horizon the
// carrier's team still had the ball; kLost: an opponent stole or intercepted it; kOut: the
// ball left the field (a goal included); kTimeout: the horizon came with the ball loose or
// in flight.
enum class RolloutEnd { kCompleted, kKept, kLost, kOut, kTimeout };
inline constexpr int kRolloutEndCount = 5;

// A success of the rollout estimate: the team kept the ball (a completed pass or kept).
inline bool rollout_success(RolloutEnd e) {
  return e == RolloutEnd::kCompleted || e == RolloutEnd::kKept;
}

// "completed", "kept", "lost", "out", "timeout": the spelling of the store and the reports.
inline const char* to_string(RolloutEnd e) {
  switch (e) {
    case RolloutEnd::kCompleted: return "completed";
    case RolloutEnd::kKept: return "kept";
    case RolloutEnd::kLost: return "lost";
    case RolloutEnd::kOut: return "out";
    case RolloutEnd::kTimeout: return "timeout";
  }
  return "timeout";
}

inline std::optional<RolloutEnd> rollout_end_from(std::string_view s) {
  for (int i = 0; i < kRolloutEndCount; ++i) {
    const auto e = static_cast<RolloutEnd>(i);
    if (s == to_string(e)) return e;
  }
  return std::nullopt;
}

}  // namespace skillscope::world
