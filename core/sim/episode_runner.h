// Runs passing-with-marking episodes with any passer policy (an Actor): the baseline
// "kick" now, the skills engine's approaches (A-not-D, D_R, D_M, SDA) once plugged in.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/sim/actor.h"
#include "core/sim/experiment.h"
#include "core/sim/sim_world.h"

namespace skillscope::sim {

struct EpisodeResult {
  EpisodeSpec spec;
  Outcome outcome = Outcome::kTimeout;
  double duration = 0;                // s of simulated time
  std::optional<double> pass_time;    // rho's last kick
  std::optional<double> steal_start;  // when T's last continuous contact began
  std::vector<BallEvent> events;      // every touch, kick and dribble change
  std::uint64_t physics_steps = 0;
};

// Sees an episode as it runs (the recorder is one); every hook is optional.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void on_start(const SimWorld&, const EpisodeSpec&) {}
  // After the actors ran: their commands of this control step.
  virtual void on_control(const SimWorld&, const std::vector<std::pair<RobotId, RobotCommand>>&) {}
  virtual void on_step(const SimWorld&, const std::vector<BallEvent>&) {}
  virtual void on_end(const SimWorld&, const EpisodeResult&) {}
};

// One episode: builds the start layout, runs rho (the policy), rho2 and T at the control
// rate and the physics at its own, until the judge decides.
EpisodeResult run_episode(const EpisodeSpec& spec, Actor& rho_policy, const ExperimentParams& p,
                          EpisodeObserver* observer = nullptr);

using PolicyFactory = std::function<std::unique_ptr<Actor>(const ExperimentParams&)>;

struct CellResult {
  int episodes = 0, successes = 0, steals = 0, out_of_bounds = 0, timeouts = 0;
  std::vector<EpisodeResult> results;
};

// `episodes` episodes 0..n-1 of one table cell, a fresh policy each.
CellResult run_cell(Experiment experiment, TakerMode opponent, double d_T, int episodes,
                    std::uint64_t seed, const PolicyFactory& policy, const ExperimentParams& p,
                    EpisodeObserver* observer = nullptr);

}  // namespace skillscope::sim
