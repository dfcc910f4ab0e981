// The referee of a simulated match: kick-offs, stops, free kicks after the ball leaves the
// field, goals, and a forced restart when the ball stalls. Produces the RefereeState the
// recorder writes (as a game controller fills it: stage time left, the next command, the
// side blue defends, and the game event that caused each STOP) and where the ball must be
// placed.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/world/field_geometry.h"
#include "core/world/world_frame.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct MatchRules {
  // Defaults: config::MatchRulesConfig (proto/skillscope_sim.proto), their single source.
  static const config::MatchRulesConfig& proto_defaults() {
    return config::MatchRulesConfig::default_instance();
  }
  double first_stop = proto_defaults().first_stop();  // s of STOP at the start
  // s between PREPARE_KICKOFF and NORMAL_START
  double kickoff_prepare = proto_defaults().kickoff_prepare();
  // s of STOP before a free kick or forced restart
  double stop_time = proto_defaults().stop_time();
  double goal_stop = proto_defaults().goal_stop();  // s of STOP after a goal
  // m/s; a ball slower than this for stall_time stalls
  double stall_speed = proto_defaults().stall_speed();
  double stall_time = proto_defaults().stall_time();  // s
  // m inside the lines where a ball that left is placed
  double placement_inset = proto_defaults().placement_inset();
  // s from the ball leaving the field to the STOP: referees (and auto-referees) see the
  // ball over the line first, so vision shows it before the command changes.
  double call_delay = proto_defaults().call_delay();
  // s of the stage; stage_time_left counts down from it
  double stage_duration = proto_defaults().stage_duration();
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
  // update() without the fields it fills on every step.
  std::optional<Eigen::Vector2d> step(double t, const world::BallState& ball,
                                      std::optional<world::TeamColor> last_touch);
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
    std::optional<world::GameEventInfo> event;  // announced with the STOP
  };
  std::optional<Pending> pending_;
  void call(double t, double duration, Next next, std::optional<world::TeamColor> team,
            std::optional<Eigen::Vector2d> placement, std::optional<world::GameEventInfo> event);
  // The command that follows the current STOP or PREPARE_KICKOFF.
  std::optional<world::Command> next_command() const;
};

}  // namespace skillscope::sim
