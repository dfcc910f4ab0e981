// Ground truth of a simulated match, built from the simulator's ball events and the
// referee's calls: each kick with its outcome, goals, outs and steals.
#pragma once

#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/sim/match/maneuver_tracker.h"
#include "core/sim/match/match_truth_params.h"
#include "core/sim/match/match_referee.h"
#include "core/world/pass_outcome.h"
#include "core/sim/sim_world.h"

namespace skillscope::sim {

struct TruthKick {
  double time = 0;
  RobotId kicker;
  double speed = 0;
  std::optional<world::PassOutcome> outcome;  // nullopt while pending; never kShotMissed
  std::optional<RobotId> receiver;
  std::optional<std::string>
      executed_skill;  // what the kicker did with the ball first (ManeuverTracker)
  double end_time = 0;
  Eigen::Vector2d start_pos = Eigen::Vector2d::Zero(), end_pos = Eigen::Vector2d::Zero();  // ball
};

class MatchTruth {
 public:
  explicit MatchTruth(const TruthParams& p = {}) : p_(p), maneuvers_(p.maneuvers) {}
  // `ball`: where the ball is after the step that produced the events.
  void on_events(const std::vector<BallEvent>& events, const Eigen::Vector2d& ball);
  void on_calls(const std::vector<RefereeCall>& calls);
  // What each robot's actor did in the control step of `dt` from `t` (its label: a skill
  // name, "keeper"...), with the true world and who holds the ball on a dribbler.
  void on_commands(double t, double dt,
                   const std::vector<std::pair<RobotId, RobotCommand>>& commands,
                   const world::WorldFrame& frame, const std::vector<RobotId>& on_dribbler);
  void finish(double t);
  std::optional<world::TeamColor> last_touch() const { return last_touch_; }

  const std::vector<TruthKick>& kicks() const { return kicks_; }
  int steals() const { return static_cast<int>(steals_.size()); }
  int count(world::PassOutcome outcome) const;
  nlohmann::ordered_json to_json(Timestamp start) const;

 private:
  void resolve(world::PassOutcome outcome, std::optional<RobotId> who, double t);
  Eigen::Vector2d ball_ = Eigen::Vector2d::Zero();

  std::vector<TruthKick> kicks_;
  std::optional<std::size_t> open_;       // the kick still in flight
  std::optional<std::size_t> deflected_;  // a kick just ended by a touch, the ball still free
  std::vector<RefereeCall> calls_;
  struct Steal {
    double time;
    RobotId by;
    world::TeamColor from;
  };
  std::vector<Steal> steals_;
  std::optional<RobotId> dribbling_;  // who had the ball on the dribbler last
  double dribble_end_ = -1e9;
  std::optional<world::TeamColor> last_touch_;
  struct Segment {
    RobotId robot;
    std::string label;
    double start = 0, end = 0;
  };
  std::vector<Segment> segments_;             // finished, in start order
  std::map<RobotId, Segment> open_segments_;  // per robot
  TruthParams p_;
  ManeuverTracker maneuvers_;
};

}  // namespace skillscope::sim
