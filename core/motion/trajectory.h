// Time-optimal bang-bang motion (trapezoidal or triangular velocity profiles), per axis
// and synchronised in 2D. Robot motion control and interception times both use it.
#pragma once

#include <Eigen/Core>

namespace skillscope::motion {

struct Limits {
  double v_max = 3.0;  // m/s
  double a_max = 3.0;  // m/s^2
};

// One axis from (p0, v0) to rest at p1. Up to three phases of constant acceleration.
class Profile1D {
 public:
  Profile1D() = default;
  double duration() const;
  double position(double t) const;  // clamps t to [0, duration]
  double velocity(double t) const;

 private:
  friend Profile1D plan_1d(double p0, double v0, double p1, double v_max, double a_max);
  double p0_ = 0, v0_ = 0;
  double t_[3] = {0, 0, 0};  // phase durations
  double a_[3] = {0, 0, 0};  // phase accelerations
};

// Plans one axis; v_max and a_max must be positive. An initial speed above v_max is
// brought down at a_max first.
Profile1D plan_1d(double p0, double v0, double p1, double v_max, double a_max);

class Trajectory2D {
 public:
  Trajectory2D() = default;
  Trajectory2D(Profile1D x, Profile1D y) : x_(x), y_(y) {}
  double duration() const;
  Eigen::Vector2d position(double t) const;
  Eigen::Vector2d velocity(double t) const;

 private:
  Profile1D x_, y_;
};

// Plans to rest at p1, splitting the limits between the axes (by bisection on the split
// angle) so that both arrive together, as in the field notes' motion-control method.
Trajectory2D plan_2d(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0,
                     const Eigen::Vector2d& p1, const Limits& limits);

// Time for a robot at (p0, v0) to reach p1 and stop there.
inline double time_to_reach(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0,
                            const Eigen::Vector2d& p1, const Limits& limits) {
  return plan_2d(p0, v0, p1, limits).duration();
}

}  // namespace skillscope::motion
