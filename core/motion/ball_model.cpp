#include "core/motion/ball_model.h"

#include <algorithm>
#include <cmath>

namespace skillscope::motion {
namespace {
struct Phases {
  double v_switch, t_slide, d_slide, t_roll, d_roll;
};
Phases phases(const BallModel& m, double v0) {
  const double as = std::abs(m.acc_slide), ar = std::abs(m.acc_roll);
  const double vs = m.k_switch * v0;
  return {vs, (v0 - vs) / as, (v0 * v0 - vs * vs) / (2 * as), vs / ar, vs * vs / (2 * ar)};
}
}  // namespace

double BallModel::distance(double v0, double t) const {
  if (v0 <= 0 || t <= 0) return 0;
  const Phases p = phases(*this, v0);
  if (t < p.t_slide) return v0 * t - 0.5 * std::abs(acc_slide) * t * t;
  const double tau = std::min(t - p.t_slide, p.t_roll);
  return p.d_slide + p.v_switch * tau - 0.5 * std::abs(acc_roll) * tau * tau;
}

double BallModel::speed(double v0, double t) const {
  if (v0 <= 0) return 0;
  t = std::max(0.0, t);
  const Phases p = phases(*this, v0);
  if (t < p.t_slide) return v0 - std::abs(acc_slide) * t;
  return std::max(0.0, p.v_switch - std::abs(acc_roll) * (t - p.t_slide));
}

double BallModel::time_to_rest(double v0) const {
  if (v0 <= 0) return 0;
  const Phases p = phases(*this, v0);
  return p.t_slide + p.t_roll;
}

double BallModel::distance_to_rest(double v0) const {
  if (v0 <= 0) return 0;
  const Phases p = phases(*this, v0);
  return p.d_slide + p.d_roll;
}

std::optional<double> BallModel::time_to_distance(double v0, double d) const {
  if (d <= 0) return 0.0;
  if (v0 <= 0) return std::nullopt;
  const Phases p = phases(*this, v0);
  const double as = std::abs(acc_slide), ar = std::abs(acc_roll);
  if (d <= p.d_slide) return (v0 - std::sqrt(std::max(0.0, v0 * v0 - 2 * as * d))) / as;
  const double rest = d - p.d_slide;
  if (rest > p.d_roll) return std::nullopt;
  const double disc = std::max(0.0, p.v_switch * p.v_switch - 2 * ar * rest);
  return p.t_slide + (p.v_switch - std::sqrt(disc)) / ar;
}

double BallModel::kick_speed_for(double d, double v_end, double v_max) const {
  // Both phases decelerate at a constant rate, so the speed left after d inverts in
  // closed form: still sliding at d when v_end >= k_switch * v0, rolling otherwise.
  const double as = std::abs(acc_slide), ar = std::abs(acc_roll), k = k_switch;
  d = std::max(0.0, d);
  v_end = std::max(0.0, v_end);
  auto left = [&](double v0) {
    const Phases p = phases(*this, v0);
    if (d <= p.d_slide) return std::sqrt(std::max(0.0, v0 * v0 - 2 * as * d));
    return std::sqrt(std::max(0.0, p.v_switch * p.v_switch - 2 * ar * (d - p.d_slide)));
  };
  if (left(v_max) <= v_end) return v_max;
  const double sliding = std::sqrt(v_end * v_end + 2 * as * d);
  if (v_end >= k * sliding) return sliding;
  // Rolling at d: v_end^2 = (k v0)^2 - 2 ar (d - v0^2 (1 - k^2) / (2 as)), solved for v0.
  // (as > 0 here: with as = 0 the ball would still slide at d.)
  return std::sqrt((v_end * v_end + 2 * ar * d) / (k * k + ar * (1 - k * k) / as));
}

}  // namespace skillscope::motion
