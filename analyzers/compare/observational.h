// The observational estimate of `skillscope compare`: for each variant, how often the
// logged episodes whose observed skill matched the variant's choice succeeded. An
// association in the logged play, not a causal effect (docs/compare.md).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "analyzers/compare/divergence.h"
#include "analyzers/compare/wilson.h"
#include "analyzers/events.h"

namespace skillscope::analyzers {

// One episode of the analyzers with each variant's choice on its first decided frame.
struct EpisodeChoice {
  RobotId robot;
  Timestamp start;
  ObservedSkill observed = ObservedSkill::kNone;
  bool success = false;        // ended in a kick, the success of Table 1
  std::optional<bool> threat;  // P at the episode's start (the skills replay)
  std::vector<std::optional<skills::Skill>> choices;  // per variant; nullopt: no decision
};

// The episodes that count for Table 1 (no set pieces, an observed skill), each with the
// choice of every variant at the first decision of its robot inside the episode.
// `decisions[v]` is variant v's decisions in frame order.
std::vector<EpisodeChoice> episode_choices(
    const std::vector<PossessionEpisode>& episodes,
    const std::vector<std::vector<VariantDecision>>& decisions);

enum class ThreatSplit : std::uint8_t { kAll, kThreat, kNoThreat };
inline constexpr std::size_t kThreatSplits = 3;
const char* threat_split_name(ThreatSplit s);  // "all", "threat", "no_threat"

struct EstimateCell {
  std::uint64_t matched = 0;    // episodes whose observed skill was the variant's choice
  std::uint64_t successes = 0;  // of them, ended in a kick
  Interval ci;                  // 95% Wilson
  double rate() const {
    return matched ? static_cast<double>(successes) / static_cast<double>(matched) : 0.0;
  }
};

struct VariantEstimate {
  std::uint64_t episodes = 0;                       // episodes with a choice of this variant
  std::array<EstimateCell, kThreatSplits> cells{};  // ThreatSplit order
};

// One estimate per variant; episodes of unknown threat count under kAll only.
std::vector<VariantEstimate> observational_estimate(const std::vector<EpisodeChoice>& episodes,
                                                    std::size_t variants);

}  // namespace skillscope::analyzers
