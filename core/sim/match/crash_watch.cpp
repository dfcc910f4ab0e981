#include "core/sim/match/crash_watch.h"

namespace skillscope::sim {

std::vector<Crash> CrashWatch::update(double t, const world::WorldFrame& f) {
  std::vector<Crash> out;
  for (const auto& a : f.robots) {
    if (a.team != world::TeamColor::kYellow) continue;
    for (const auto& b : f.robots) {
      if (b.team != world::TeamColor::kBlue) continue;
      const Eigen::Vector2d ab = b.pos - a.pos;
      const double d = ab.norm();
      if (d > touch_ || d < 1e-9) continue;
      const Eigen::Vector2d u = ab / d;
      const double a_in = a.vel.dot(u), b_in = -b.vel.dot(u);  // each one's speed at the other
      const double closing = a_in + b_in;
      if (closing < speed_) continue;
      const auto key = std::make_pair(RobotId{a.team, a.id}, RobotId{b.team, b.id});
      const auto it = last_.find(key);
      if (it != last_.end() && t - it->second < cooldown_) continue;
      last_[key] = t;
      Crash c;
      c.violator = a_in >= b_in ? key.first : key.second;
      c.victim = a_in >= b_in ? key.second : key.first;
      c.where = (a.pos + b.pos) / 2;
      c.speed = closing;
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace skillscope::sim
