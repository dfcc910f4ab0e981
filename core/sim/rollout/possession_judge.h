// Judges a team-play rollout (docs/compare.md, "Rollouts"): it runs until the possession it
// starts in ends as the match's ground truth counts possessions (match_truth.h): the team's
// first kick resolved (completed by a teammate's touch, intercepted, out, a goal, or
// kicked again before anyone got it), or a steal from it (an opponent taking the ball on its
// dribbler within steal_window of the team's). The opponents taking the ball any other way
// (a loose ball, a clearance), or the ball leaving the field without a kick, end it with no
// possession counted, as the truth counts none; so does the horizon unless the team still
// holds the ball then.
#pragma once

#include <optional>
#include <vector>

#include "core/sim/match/match_truth_params.h"
#include "core/sim/sim_world.h"
#include "core/world/rollout_end.h"

namespace skillscope::sim {

struct PossessionJudgeParams {
  TruthParams truth;             // kicker_grace, steal_window
  double horizon = 15.0;         // s of simulated time
  double holder_distance = 0.2;  // m: at the horizon the team holds the ball this near
  double ball_radius = 0.0215;   // m, for the field lines
};

class PossessionJudge {
 public:
  // `team` attacks the goal at x = attack_side * length / 2.
  PossessionJudge(const PossessionJudgeParams& p, world::TeamColor team, int attack_side)
      : p_(p), team_(team), side_(attack_side) {}
  // Call after every physics step with the events of that step.
  std::optional<world::RolloutEnd> update(const SimWorld& world,
                                          const std::vector<BallEvent>& events);
  bool in_flight() const { return kicker_.has_value(); }
  int kicks() const { return kicks_; }
  bool scored() const { return scored_; }

 private:
  std::optional<world::RolloutEnd> on_event(const BallEvent& e);

  PossessionJudgeParams p_;
  world::TeamColor team_;
  int side_;
  std::optional<RobotId> kicker_;  // of the team's kick still open
  double kick_time_ = 0;
  std::optional<RobotId> dribbling_;  // who had the ball on the dribbler last
  double dribble_end_ = -1e18;
  int kicks_ = 0;
  bool scored_ = false;
};

}  // namespace skillscope::sim
