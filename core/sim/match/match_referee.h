// The referee of a simulated match: kick-offs, stops, free kicks after the ball leaves the
// field, goals, a forced restart when the ball stalls, and the game's stages: the first
// half, half time with the teams switching sides, the second half and the end. Produces the
// RefereeState the recorder writes (as a game controller fills it: stage time left, the next
// command, the side blue defends, and the game event that caused each STOP) and where the ball must
// be placed.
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
  // Ball placement: m of the designated position the ball must lie within, s before the
  // referee places it by hand, m every robot keeps from touching the placed ball.
  double placement_tolerance = proto_defaults().placement_tolerance();
  double placement_timeout = proto_defaults().placement_timeout();
  double placement_clearance = proto_defaults().placement_clearance();
  // m/s of closing speed that makes a collision of opponents a crash (a foul that does
  // not stop play), and s before the same pair is called again.
  double crash_speed = proto_defaults().crash_speed();
  double crash_cooldown = proto_defaults().crash_cooldown();
  // Half time, once stage_duration of the first half has run: s of HALT in
  // NORMAL_HALF_TIME, then (NORMAL_SECOND_HALF_PRE, sides switched) s of STOP while the
  // robots cross to their new halves before the second half's kick-off.
  double half_time = proto_defaults().half_time();
  double side_change_stop = proto_defaults().side_change_stop();
};

// kHalt: robots stand still (half time, after the game).
enum class MatchPhase { kStop, kPlacement, kPrepareKickoff, kRunning, kHalt };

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
  // Blue defends the negative x goal in the first half, the positive one in the second;
  // robot 0 keeps goal for both teams.
  MatchReferee(const world::FieldGeometry& field, const MatchRules& rules);

  // Advances to time t with the true ball; returns a placement when the referee moves the
  // ball by hand (a failed ball placement). `last_touch` is the team that touched the ball
  // last; `ball_clearance` the gap, m, between the ball and the nearest robot's body.
  std::optional<Eigen::Vector2d> update(double t, const world::BallState& ball,
                                        std::optional<world::TeamColor> last_touch,
                                        double ball_clearance = 1e9);
  // A crash seen this step (crash_watch.h): a foul for `violator`'s team, counted and
  // announced at once; play goes on.
  void crash(double t, const RobotId& violator, const RobotId& victim, const Eigen::Vector2d& where,
             double speed);

  // A logged referee state resumed as running play (a rollout's start, docs/compare.md): a
  // logged free kick or kick-off, or the one a STOP or ball placement leads to (its
  // next_command), is taken by its team as a free kick; anything else resumes as a force
  // start. The logged team info and sides stay.
  void resume(const world::RefereeState& logged);

  const world::RefereeState& state() const { return state_; }
  MatchPhase phase() const { return phase_; }
  // The team kicking off or taking the free kick now (nullopt after a forced start).
  std::optional<world::TeamColor> restart_team() const { return restart_team_; }
  // Where the ball must go while the restart team places it (BALL_PLACEMENT_*).
  std::optional<Eigen::Vector2d> designated_position() const { return state_.designated_position; }
  std::vector<RefereeCall> take_calls() { return std::exchange(calls_, {}); }

 private:
  enum class Next { kKickoff, kFreeKick, kForceStart };
  void command(world::Command c, double t);
  // update() without the fields it fills on every step.
  std::optional<Eigen::Vector2d> step(double t, const world::BallState& ball,
                                      std::optional<world::TeamColor> last_touch,
                                      double ball_clearance);
  // The end of a STOP: ball placement when the ball is away from its restart spot, else
  // the restart itself.
  std::optional<Eigen::Vector2d> end_stop(double t, const world::BallState& ball);
  void restart(double t);
  // The placing team's progress (BALL_PLACEMENT_*).
  std::optional<Eigen::Vector2d> follow_placement(double t, const world::BallState& ball,
                                                  double ball_clearance);
  void announce(world::GameEventInfo e, double t);
  void stop(double t, double duration, Next next, std::optional<world::TeamColor> team,
            std::optional<Eigen::Vector2d> placement);
  // The stage changes that time brings (half time, second half, the end); a ball spot
  // when the referee puts the ball on the centre mark.
  std::optional<Eigen::Vector2d> follow_stages(double t);
  // The team attacking the goal at +x.
  world::TeamColor attacks_positive() const;

  world::FieldGeometry field_;
  MatchRules rules_;
  world::RefereeState state_;
  MatchPhase phase_ = MatchPhase::kStop;
  double phase_end_ = 0;
  double stage_end_ = 0;  // s: when the current stage's stage_time_left reaches 0
  Next next_ = Next::kKickoff;
  std::optional<world::TeamColor> restart_team_ = world::TeamColor::kBlue;
  world::TeamColor first_kickoff_ = world::TeamColor::kBlue;  // the first half's
  std::optional<Eigen::Vector2d> placement_;
  bool place_by_hand_ = false;  // the placement failed: the referee moves the ball
  double placement_start_ = 0;
  Eigen::Vector2d placement_from_ = Eigen::Vector2d::Zero();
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
