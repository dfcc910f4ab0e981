// A counterfactual rollout (`skillscope compare --rollouts`, docs/compare.md): the simulator
// started from a logged world frame, both teams playing the match's team play (the
// carrier's team on one skill variant's SDA and skills with its own team's play, the
// opponents on the baseline's skills with theirs), until the possession it starts in ends
// as the match's ground truth counts possessions, or the horizon comes. The older model
// stays as an option: the carrier alone on the variant, the opponents nearest the ball
// pressing it as the passing experiment's takers, its teammates getting open, everyone
// else holding.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/judging.h"
#include "core/sim/match/match_truth_params.h"
#include "core/sim/match/team_controller.h"
#include "core/sim/sim_config.h"
#include "core/sim/sim_config_io.h"
#include "core/sim/taker_actor.h"
#include "core/sim/teammate_actor.h"
#include "core/skills/skills_config.h"
#include "core/world/rollout_end.h"
#include "core/world/world_frame.h"

namespace skillscope::sim {

// How the opponents play: the match's team play (kPlay, with the opponent's TeamPlay), or
// the older model's takers: all drive-to-ball, all clear-ball, or each one drawn from the
// rollout's seed (the same draw for every variant).
enum class RolloutOpponent { kDrive, kClear, kMix, kPlay };
const char* rollout_opponent_name(RolloutOpponent o);  // "drive", "clear", "mix", "play"

struct RolloutParams {
  SimParams sim;
  TakerParams taker;
  // The teammates get open in a box of this area's size centred on where they start
  // (clipped to the field), and receive.
  TeammateParams teammate;
  // Defaults: the passing-with-marking experiment's (config::ExperimentConfig) and the
  // match's (config::TeamPlayConfig), their single source.
  static const config::ExperimentConfig& experiment_defaults() {
    return config::ExperimentConfig::default_instance();
  }
  double control_dt = experiment_defaults().control_dt();  // s between two commands
  // The steal, reception and own-contact rules: the experiment's (judging.h).
  JudgeParams judge;
  // m: at the horizon the team keeps the ball when its robot is the nearest to it and this
  // near (sim.match.yellow_play.holder_distance).
  double holder_distance = config::TeamPlayConfig::default_instance().holder_distance();
  // Each rollout moves every robot and the ball off the logged estimate by up to this
  // much per axis (uniform), and turns every robot by up to heading_jitter: the rollouts
  // sample the uncertainty of the fused frame (the same draw for every variant).
  double position_jitter = experiment_defaults().position_jitter();    // m
  double heading_jitter = experiment_defaults().heading_jitter_rad();  // rad
  double horizon = 15.0;                                               // s of simulated time
  int pressers = 2;  // takers: opponents nearest the ball that press it
  RolloutOpponent opponent = RolloutOpponent::kPlay;
  // Team play (kPlay): each team's play by colour (sim.match.*_play, or a fitted part), the
  // match's carrier hand-over and supporters, the truth's windows that end a possession,
  // the s between two commands, and the skills of the opponents of the carrier's team (the
  // baseline's: the variants differ in the carrier's team only).
  TeamPlay yellow_play, blue_play;
  TeamParams team;
  TruthParams truth;
  double match_control_dt = config::MatchConfig::default_instance().control_dt();
  skills::SkillsConfig opponent_skills;
};

// The simulator's settings of a project config as rollout parameters (horizon, pressers
// and opponent stay at their defaults for the caller).
RolloutParams rollout_params_from(const SimSettings& s);

// Where a rollout starts: a fused frame (SI units; its field, every robot's and the ball's
// position and velocity) and the carrier.
struct RolloutStart {
  world::WorldFrame frame;
  RobotId carrier;
};

struct RolloutResult {
  world::RolloutEnd end = world::RolloutEnd::kTimeout;
  bool at_horizon = false;  // ended by the horizon
  bool scored = false;      // team play: kept by a goal of the carrier's team
  double duration = 0;      // s of simulated time
  int kicks = 0;            // by the carrier's team
  std::uint64_t physics_steps = 0;
};

// Whether `start` can be rolled out: it has a ball and the carrier is in the frame.
bool can_roll_out(const RolloutStart& start);

// Why `start` cannot be rolled out ("no ball", "carrier not seen"), or nullopt.
std::optional<std::string> why_not_rolled_out(const RolloutStart& start);

// Rollout `index` of `seed`: every random draw (the mix of takers, the skills' ERRT) comes
// from (seed, index) alone, so two variants rolled out with the same pair are paired.
// `skills.seed` is replaced by that draw. Precondition: can_roll_out(start).
RolloutResult run_rollout(const RolloutStart& start, const skills::SkillsConfig& skills,
                          const RolloutParams& params, std::uint64_t seed, std::uint64_t index);

}  // namespace skillscope::sim
