// The simulator's part of the project config (proto/skillscope_sim.proto): range checks
// and translation to the simulator's parameter structs.
#pragma once

#include <string>

#include "core/common/result.h"
#include "core/sim/experiment.h"
#include "core/sim/match/match_runner.h"
#include "core/sim/sim_recorder.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

// Everything a `skillscope sim` run is tuned by.
struct SimSettings {
  ExperimentParams experiment;  // physics, taker, teammate, the baseline passer
  RecorderParams recorder;      // an episode's log (`sim exp1|exp2 --record`)
  MatchParams match;            // physics, referee, supporters, recorder; duration and
                                // seed are left at their defaults for the caller
};

// Every field in range; the error names it, e.g. "sim.dribbler.width".
Status validate_sim_config(const config::SimConfig& cfg, const std::string& source);

// Validates, then translates; unset fields take the proto defaults. The default message
// gives the structs' defaults.
Result<SimSettings> sim_settings_from(const config::SimConfig& cfg, const std::string& source);

// Per-message translations of a message validate_sim_config accepted.
SimParams sim_params_from(const config::SimConfig& cfg);
ApproachParams approach_params_from(const config::ApproachConfig& m);
TakerParams taker_params_from(const config::TakerConfig& m);
TeammateParams teammate_params_from(const config::TeammateConfig& m);
KickPolicyParams kick_policy_params_from(const config::KickPolicyConfig& m);
ExperimentParams experiment_params_from(const config::SimConfig& cfg);
CameraParams camera_params_from(const config::CameraConfig& m);
RecorderParams recorder_params_from(const config::RecorderConfig& m);
MatchRules match_rules_from(const config::MatchRulesConfig& m);
MatchParams match_params_from(const config::SimConfig& cfg);
TeamPlay team_play_from(const config::TeamPlayConfig& m);

}  // namespace skillscope::sim
