// What a robot did with the ball before each of its kicks, from the simulator's true
// state: the ball skill (K, A-not-D, D_R, D_M) its actor ran while the robot handled the
// ball. Actors label their commands with the skill they run even while still driving to
// a loose ball; only the time the robot had the ball counts as executing the skill.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/sim/actor.h"
#include "core/sim/sim_world.h"
#include "core/world/world_frame.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct ManeuverParams {
  // A robot running a dribbling skill or K handles the ball while it is on its dribbler;
  // one running A-not-D, which works the ball without touching it, or K (the kick that ends
  // such an approach) also while the ball lies within `reach` of its centre and moves
  // slower than `slow` relative to it.
  // Defaults: config::MatchTruthConfig (proto/skillscope_sim.proto), their single source.
  static const config::MatchTruthConfig& proto_defaults() {
    return config::MatchTruthConfig::default_instance();
  }
  double reach = proto_defaults().reach();  // m
  double slow = proto_defaults().slow();    // m/s
  double gap = proto_defaults().gap();      // s without handling that ends a stretch
  // s: a kick this soon after taking the ball is K (the paper's "kick")
  double kick_at_once = proto_defaults().kick_at_once();
  double min_skill_time = proto_defaults().min_skill_time();  // s a maneuvering skill must have run
};

class ManeuverTracker {
 public:
  explicit ManeuverTracker(ManeuverParams p = {}) : p_(p) {}

  // One control step of `dt` seconds from `t`: each robot's command (its label), the true
  // world, and the robots holding the ball on their dribbler.
  void on_step(double t, double dt, const std::vector<std::pair<RobotId, RobotCommand>>& commands,
               const world::WorldFrame& frame, const std::vector<RobotId>& on_dribbler);

  // The skill `robot` executed with the ball before kicking at `t`: "K", "AnotD", "DR",
  // "DM", or nullopt when it ran no ball skill then (a keeper's or a set-piece kick).
  std::optional<std::string> executed_before_kick(const RobotId& robot, double t) const;

 private:
  struct Stretch {
    double since = 0, last = -1e9;
    std::map<std::string, double> time_in;  // label -> seconds while handling
  };
  ManeuverParams p_;
  std::map<RobotId, Stretch> stretches_;
};

bool is_ball_skill(const std::string& label);  // K, AnotD, DR or DM

}  // namespace skillscope::sim
