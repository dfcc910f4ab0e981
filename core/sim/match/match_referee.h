// The referee of a simulated match: kick-offs, stops, free kicks after the ball leaves the
// field, goals, and a forced restart when the ball stalls. Produces the RefereeState the
// recorder writes and where the ball must be placed.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/world/field_geometry.h"
#include "core/world/world_frame.h"

namespace skillscope::sim {

struct MatchRules {
  double first_stop = 1.0;        // s of STOP at the start
  double kickoff_prepare = 2.0;   // s between PREPARE_KICKOFF and NORMAL_START
  double stop_time = 1.5;         // s of STOP before a free kick or forced restart
  double goal_stop = 2.5;         // s of STOP after a goal
  double stall_speed = 0.1;       // m/s; a ball slower than this for stall_time stalls
  double stall_time = 6.0;        // s
  double placement_inset = 0.2;   // m inside the lines where a ball that left is placed
  // s from the ball leaving the field to the STOP: referees (and auto-referees) see the
  // ball over the line first, so vision shows it before the command changes.
  double call_delay = 0.3;
};

enum class MatchPhase { kStop, kPrepareKickoff, kRunning };

// A decision of the referee, for the ground truth.
struct RefereeCall {
  double time = 0;
  enum class Kind { kGoal, kOutTouchLine, kOutGoalLine, kStall } kind = Kind::kStall;
  std::optional<world::TeamColor> team;  // scorer, or the team that touched last
  Eigen::Vector2d where = Eigen::Vector2d::Zero();
};
const char* call_name(RefereeCall::Kind k);

class MatchReferee {
 public:
  // Blue defends the negative x goal; robot 0 keeps goal for both teams.
  MatchReferee(const world::FieldGeometry& field, const MatchRules& rules);

  // Advances to time t with the true ball; returns a placement when the ball must be
  // moved (a restart spot). `last_touch` is the team that touched the ball last.
  std::optional<Eigen::Vector2d> update(double t, const world::BallState& ball,
                                        std::optional<world::TeamColor> last_touch);

  const world::RefereeState& state() const { return state_; }
  MatchPhase phase() const { return phase_; }
  // The team kicking off or taking the free kick now (nullopt after a forced start).
  std::optional<world::TeamColor> restart_team() const { return restart_team_; }
  std::vector<RefereeCall> take_calls() { return std::exchange(calls_, {}); }

 private:
  enum class Next { kKickoff, kFreeKick, kForceStart };
  void command(world::Command c, double t);
  void stop(double t, double duration, Next next, std::optional<world::TeamColor> team,
            std::optional<Eigen::Vector2d> placement);

  world::FieldGeometry field_;
  MatchRules rules_;
  world::RefereeState state_;
  MatchPhase phase_ = MatchPhase::kStop;
  double phase_end_ = 0;
  Next next_ = Next::kKickoff;
  std::optional<world::TeamColor> restart_team_ = world::TeamColor::kBlue;
  std::optional<Eigen::Vector2d> placement_;
  std::optional<double> slow_since_;
  std::vector<RefereeCall> calls_;
  // A call made but not yet announced: its STOP goes out call_delay later.
  struct Pending {
    double at;
    double duration;
    Next next;
    std::optional<world::TeamColor> team;
    std::optional<Eigen::Vector2d> placement;
    std::optional<world::TeamColor> scorer;
    Eigen::Vector2d where;
  };
  std::optional<Pending> pending_;
  void call(double t, double duration, Next next, std::optional<world::TeamColor> team,
            std::optional<Eigen::Vector2d> placement, std::optional<world::TeamColor> scorer = std::nullopt,
            Eigen::Vector2d where = Eigen::Vector2d::Zero());
};

}  // namespace skillscope::sim
