// The ground truth of a recorded run as JSON (docs/sim.md describes every field).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/time.h"
#include "core/sim/episode_runner.h"

namespace skillscope::sim {

// What one robot's actor did during one control step.
struct ActionRecord {
  double time = 0;  // s
  RobotId robot;
  std::string label;  // the actor's label: the skill executed, once skills drive rho
  bool dribbler = false;
  bool kick_armed = false;
};

nlohmann::ordered_json ground_truth_json(const std::vector<BallEvent>& events,
                                         const std::vector<ActionRecord>& actions,
                                         const EpisodeResult* result, Timestamp start,
                                         double duration, std::uint64_t seed,
                                         std::uint64_t episode);

}  // namespace skillscope::sim
