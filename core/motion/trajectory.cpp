#include "core/motion/trajectory.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace skillscope::motion {
namespace {
double sgn(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
}  // namespace

double Profile1D::duration() const { return t_[0] + t_[1] + t_[2]; }

double Profile1D::position(double t) const {
  double p = p0_, v = v0_;
  t = std::max(0.0, t);
  for (int i = 0; i < 3; ++i) {
    const double dt = std::min(t, t_[i]);
    p += v * dt + 0.5 * a_[i] * dt * dt;
    v += a_[i] * dt;
    t -= dt;
    if (t <= 0) break;
  }
  return p;
}

double Profile1D::velocity(double t) const {
  double v = v0_;
  t = std::max(0.0, t);
  for (int i = 0; i < 3; ++i) {
    const double dt = std::min(t, t_[i]);
    v += a_[i] * dt;
    t -= dt;
    if (t <= 0) break;
  }
  return t > 0 ? 0.0 : v;  // past the end the axis is at rest
}

Profile1D plan_1d(double p0, double v0, double p1, double v_max, double a_max) {
  Profile1D p;
  p.p0_ = p0;
  p.v0_ = v0;
  const double a = a_max;
  const double d = p1 - p0;
  const double d_stop = v0 * std::abs(v0) / (2 * a);  // signed distance to stop from v0
  const double rest = d - d_stop;
  if (std::abs(rest) < 1e-12) {  // braking alone arrives
    p.t_[0] = std::abs(v0) / a;
    p.a_[0] = -sgn(v0) * a;
    return p;
  }
  const double dir = sgn(rest);
  if (dir * v0 > v_max) {
    // Too fast toward the target: slow to v_max, cruise, brake (cruise >= 0, see above).
    p.t_[0] = (dir * v0 - v_max) / a;
    p.a_[0] = -dir * a;
    p.t_[1] = std::abs(rest) / v_max;
    p.t_[2] = v_max / a;
    p.a_[2] = -dir * a;
    return p;
  }
  // Accelerate toward the target (through zero if v0 points away), then brake to rest.
  const double vp2 = a * dir * d + 0.5 * v0 * v0;  // triangular peak speed squared
  double vp = std::sqrt(std::max(0.0, vp2));
  double cruise = 0;
  if (vp > v_max) {
    vp = v_max;
    const double d_acc = dir * (v_max * v_max - v0 * v0) / (2 * a);
    const double d_dec = dir * v_max * v_max / (2 * a);
    cruise = std::abs(d - d_acc - d_dec) / v_max;
  }
  p.t_[0] = std::max(0.0, (vp - dir * v0) / a);
  p.a_[0] = dir * a;
  p.t_[1] = cruise;
  p.t_[2] = vp / a;
  p.a_[2] = -dir * a;
  return p;
}

double Trajectory2D::duration() const { return std::max(x_.duration(), y_.duration()); }

Eigen::Vector2d Trajectory2D::position(double t) const { return {x_.position(t), y_.position(t)}; }

Eigen::Vector2d Trajectory2D::velocity(double t) const { return {x_.velocity(t), y_.velocity(t)}; }

Trajectory2D plan_2d(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0,
                     const Eigen::Vector2d& p1, const Limits& limits) {
  auto plan = [&](double alpha) {
    const double c = std::cos(alpha), s = std::sin(alpha);
    return Trajectory2D(plan_1d(p0.x(), v0.x(), p1.x(), limits.v_max * c, limits.a_max * c),
                        plan_1d(p0.y(), v0.y(), p1.y(), limits.v_max * s, limits.a_max * s));
  };
  auto gap = [&](double alpha) {  // rises with alpha: less budget for x, more for y
    const double c = std::cos(alpha), s = std::sin(alpha);
    return plan_1d(p0.x(), v0.x(), p1.x(), limits.v_max * c, limits.a_max * c).duration() -
           plan_1d(p0.y(), v0.y(), p1.y(), limits.v_max * s, limits.a_max * s).duration();
  };
  double lo = 1e-4, hi = kPi / 2 - 1e-4;
  if (gap(lo) >= 0) return plan(lo);
  if (gap(hi) <= 0) return plan(hi);
  for (int i = 0; i < 24; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) < 0 ? lo : hi) = mid;
  }
  return plan(0.5 * (lo + hi));
}

}  // namespace skillscope::motion
