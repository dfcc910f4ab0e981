// Small fixed-size Kalman filters: constant velocity in the plane, and a wrapped angle.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace skillscope::world {

// State [x, y, vx, vy]; discrete white-noise acceleration model; time in seconds. With
// isotropic noise the axes never correlate, so each is a 2-state filter of its own; and
// since both axes start with the same variances and see the same dt and noise, their
// covariances are equal at all times: one copy serves both (half the arithmetic, the
// same numbers bit for bit).
class PlanarVelocityFilter {
 public:
  void reset(double t, const Eigen::Vector2d& pos, double pos_sigma, double vel_sigma,
             const Eigen::Vector2d& vel = Eigen::Vector2d::Zero());
  // Advances to time t (nothing when t is not later) with random acceleration of standard
  // deviation accel_sigma.
  void predict(double t, double accel_sigma);
  // Normalised innovation squared of a position measurement with noise sigma.
  double nis(const Eigen::Vector2d& z, double sigma) const;
  void update(const Eigen::Vector2d& z, double sigma);
  // Adds velocity variance as if injected `since` seconds ago (at the previous update):
  // a kick or collision in between that the model could not foresee.
  void inflate_velocity(double sigma, double since = 0);
  // Sets the velocity, keeping positions; used when a track stops extrapolating.
  void set_velocity(const Eigen::Vector2d& v);
  void set_position(const Eigen::Vector2d& p);

  Eigen::Vector2d pos() const { return {p_[0], p_[1]}; }
  Eigen::Vector2d vel() const { return {v_[0], v_[1]}; }
  double time() const { return t_; }
  // Position variance of one axis (both axes are equal).
  double pos_variance() const { return pp_; }

 private:
  double p_[2] = {0, 0}, v_[2] = {0, 0};  // state per axis
  double pp_ = 1, pv_ = 0, vv_ = 1;       // covariance of each axis
  double t_ = 0;
};

// Per axis [p, v, a] with a Singer acceleration (decays with time constant tau, driven by
// white jerk): follows a ball's unknown, piecewise constant deceleration without bias.
// The axes are independent because the measurement noise is isotropic, and share one
// covariance as in PlanarVelocityFilter.
class PlanarAccelFilter {
 public:
  void reset(double t, const Eigen::Vector2d& pos, double pos_sigma, double vel_sigma,
             double acc_sigma);
  void predict(double t, double jerk_sigma, double accel_tau);
  // Mean position at t without touching the state (gating; decay ignored over short gaps).
  Eigen::Vector2d predicted_pos(double t) const;
  double nis(const Eigen::Vector2d& z, double sigma) const;
  void update(const Eigen::Vector2d& z, double sigma);
  // As PlanarVelocityFilter::inflate_velocity; also forgets the acceleration.
  void inflate_velocity(double sigma, double since, double acc_sigma);
  void set_velocity(const Eigen::Vector2d& v);
  void set_acceleration(const Eigen::Vector2d& a);
  void set_position(const Eigen::Vector2d& p);

  Eigen::Vector2d pos() const { return {x_[0].p, x_[1].p}; }
  Eigen::Vector2d vel() const { return {x_[0].v, x_[1].v}; }
  Eigen::Vector2d accel() const { return {x_[0].a, x_[1].a}; }
  double time() const { return t_; }
  // For the fixed-lag smoother (ball_smoother.h): [p, v, a] of each axis as a column, one
  // axis' covariance (both are equal), and the mean's transition over dt.
  Eigen::Matrix<double, 3, 2> state() const;
  Eigen::Matrix3d covariance() const;
  static Eigen::Matrix3d transition(double dt, double accel_tau);

 private:
  struct Axis {
    double p = 0, v = 0, a = 0;
  };
  Axis x_[2];
  // The six distinct entries of each axis' symmetric 3x3 covariance.
  double p00_ = 1, p01_ = 0, p02_ = 0, p11_ = 1, p12_ = 0, p22_ = 1;
  double t_ = 0;
};

// State [theta, omega]; innovations and the state angle are wrapped to (-pi, pi].
class AngleFilter {
 public:
  void reset(double t, double theta, double theta_sigma, double omega_sigma);
  void predict(double t, double alpha_sigma);
  void update(double z, double sigma);
  void set_omega(double omega) { omega_ = omega; }

  double angle() const { return theta_; }
  double omega() const { return omega_; }
  double time() const { return t_; }

 private:
  double theta_ = 0, omega_ = 0;
  double p00_ = 1, p01_ = 0, p11_ = 1;  // symmetric covariance
  double t_ = 0;
};

using skillscope::wrap_angle;  // core/common/angles.h

// Inline: these run for every detection, from other translation units.

inline void PlanarVelocityFilter::predict(double t, double accel_sigma) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  const double q = accel_sigma * accel_sigma;
  const double dt2 = dt * dt;
  // F = [1 dt; 0 1], Q = q [dt^4/4 dt^3/2; dt^3/2 dt^2].
  for (int a = 0; a < 2; ++a) p_[a] += dt * v_[a];
  const double pp = pp_ + 2 * dt * pv_ + dt2 * vv_ + q * dt2 * dt2 / 4;
  const double pv = pv_ + dt * vv_ + q * dt2 * dt / 2;
  vv_ += q * dt2;
  pp_ = pp;
  pv_ = pv;
  t_ = t;
}

inline double PlanarVelocityFilter::nis(const Eigen::Vector2d& z, double sigma) const {
  double sum = 0;
  for (int a = 0; a < 2; ++a) {
    const double y = z(a) - p_[a];
    sum += y * y / (pp_ + sigma * sigma);
  }
  return sum;
}

inline void PlanarVelocityFilter::update(const Eigen::Vector2d& z, double sigma) {
  const double s = pp_ + sigma * sigma;
  const double kp = pp_ / s, kv = pv_ / s;
  for (int a = 0; a < 2; ++a) {
    const double y = z(a) - p_[a];
    p_[a] += kp * y;
    v_[a] += kv * y;
  }
  // P - K H P with H = [1 0].
  const double pp = pp_ - kp * pp_, pv = pv_ - kp * pv_, vv = vv_ - kv * pv_;
  pp_ = pp;
  pv_ = pv;
  vv_ = vv;
}

inline Eigen::Vector2d PlanarAccelFilter::predicted_pos(double t) const {
  const double dt = std::max(0.0, t - t_);
  return pos() + dt * vel() + 0.5 * dt * dt * accel();
}

inline void AngleFilter::predict(double t, double alpha_sigma) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  theta_ = wrap_angle(theta_ + dt * omega_);
  const double q = alpha_sigma * alpha_sigma;
  const double dt2 = dt * dt;
  // P' = F P F^T + Q with F = [1 dt; 0 1], written out.
  const double n00 = p00_ + 2 * dt * p01_ + dt2 * p11_ + q * dt2 * dt2 / 4;
  const double n01 = p01_ + dt * p11_ + q * dt2 * dt / 2;
  const double n11 = p11_ + q * dt2;
  p00_ = n00;
  p01_ = n01;
  p11_ = n11;
  t_ = t;
}

inline void AngleFilter::update(double z, double sigma) {
  const double y = wrap_angle(z - theta_);
  const double s = p00_ + sigma * sigma;
  const double k0 = p00_ / s, k1 = p01_ / s;
  theta_ = wrap_angle(theta_ + k0 * y);
  omega_ += k1 * y;
  // P - K P.row(0), symmetrised as in PlanarAccelFilter::update.
  const double n00 = p00_ - k0 * p00_;
  const double n01 = 0.5 * ((p01_ - k0 * p01_) + (p01_ - k1 * p00_));
  const double n11 = p11_ - k1 * p01_;
  p00_ = n00;
  p01_ = n01;
  p11_ = n11;
}

}  // namespace skillscope::world
