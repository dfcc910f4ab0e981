#include "core/sim/judging.h"

#include <cmath>

#include "core/common/angles.h"

namespace skillscope::sim {

JudgeParams judge_params_from(const config::ExperimentConfig& e) {
  JudgeParams p;
  p.steal_time = e.steal_time();
  p.steal_tolerance = e.steal_tolerance();
  p.own_contact_time = e.own_contact_time();
  p.receive_bearing = e.receive_bearing_rad();
  return p;
}

bool ball_out_of_field(const Eigen::Vector2d& ball, const world::FieldGeometry& field,
                       double ball_radius) {
  return std::abs(ball.x()) > field.length / 2 + ball_radius ||
         std::abs(ball.y()) > field.width / 2 + ball_radius;
}

bool receives(const world::RobotState& receiver, const Eigen::Vector2d& ball,
              const JudgeParams& p) {
  const Eigen::Vector2d rel = ball - receiver.pos;
  const double bearing = std::atan2(rel.y(), rel.x()) - receiver.heading;
  return std::abs(std::remainder(bearing, 2 * kPi)) <= p.receive_bearing;
}

bool StealTimer::update(double now, std::optional<double> distance) {
  if (distance && *distance <= reach_) {
    if (!start_) start_ = now;
    return now - *start_ >= time_ - 1e-9;
  }
  start_.reset();
  return false;
}

}  // namespace skillscope::sim
