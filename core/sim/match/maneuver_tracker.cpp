#include "core/sim/match/maneuver_tracker.h"

#include <algorithm>

namespace skillscope::sim {

bool is_ball_skill(const std::string& label) {
  return label == "K" || label == "AnotD" || label == "DR" || label == "DM";
}

void ManeuverTracker::on_step(double t, double dt,
                              const std::vector<std::pair<RobotId, RobotCommand>>& commands,
                              const world::WorldFrame& frame,
                              const std::vector<RobotId>& on_dribbler) {
  if (!frame.ball) return;
  for (const auto& [ref, cmd] : commands) {
    const auto r = frame.robot(ref.team, ref.id);
    if (!r) continue;
    const bool held = std::find(on_dribbler.begin(), on_dribbler.end(), ref) != on_dribbler.end();
    // A-not-D works the ball without touching it, and so does the K that ends it (the kicker
    // fires as the robot reaches the ball): both handle a slow ball within reach.
    const bool near = (cmd.label == "AnotD" || cmd.label == "K") &&
                      ((*r)->pos - frame.ball->pos).norm() <= p_.reach &&
                      (frame.ball->vel - (*r)->vel).norm() <= p_.slow;
    if (!held && !near) continue;
    Stretch& s = stretches_[ref];
    if (t - s.last > p_.gap + 1e-9) s = Stretch{t, t, {}};
    s.last = t + dt;
    s.time_in[cmd.label] += dt;
  }
}

std::optional<std::string> ManeuverTracker::executed_before_kick(const RobotId& robot,
                                                                 double t) const {
  const auto it = stretches_.find(robot);
  if (it == stretches_.end() || t - it->second.last > p_.gap + 1e-9) return std::nullopt;
  const Stretch& s = it->second;
  double skill_time = 0;
  for (const auto& [label, secs] : s.time_in)
    if (is_ball_skill(label)) skill_time += secs;
  if (skill_time <= 0) return std::nullopt;  // handled the ball in another role
  if (t - s.since < p_.kick_at_once) return std::string("K");
  std::string best;
  double best_time = p_.min_skill_time;
  for (const char* label : {"AnotD", "DR", "DM"}) {
    const auto f = s.time_in.find(label);
    if (f != s.time_in.end() && f->second >= best_time) {
      best = label;
      best_time = f->second;
    }
  }
  return best.empty() ? std::string("K") : best;
}

}  // namespace skillscope::sim
