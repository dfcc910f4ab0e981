// Small fixed-size Kalman filters: constant velocity in the plane, and a wrapped angle.
#pragma once

#include <Eigen/Core>

namespace skillscope::world {

// State [x, y, vx, vy]; discrete white-noise acceleration model; time in seconds. With
// isotropic noise the axes never correlate, so each is a 2-state filter of its own.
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

  Eigen::Vector2d pos() const { return {x_[0].p, x_[1].p}; }
  Eigen::Vector2d vel() const { return {x_[0].v, x_[1].v}; }
  double time() const { return t_; }
  // Position variance of one axis (both are equal unless reset differently).
  double pos_variance() const { return x_[0].pp; }

 private:
  struct Axis {
    double p = 0, v = 0;            // state
    double pp = 1, pv = 0, vv = 1;  // covariance
  };
  Axis x_[2];
  double t_ = 0;
};

// Per axis [p, v, a] with a Singer acceleration (decays with time constant tau, driven by
// white jerk): follows a ball's unknown, piecewise constant deceleration without bias.
// The axes are independent because the measurement noise is isotropic.
class PlanarAccelFilter {
 public:
  void reset(double t, const Eigen::Vector2d& pos, double pos_sigma, double vel_sigma, double acc_sigma);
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

  Eigen::Vector2d pos() const { return {x_[0](0), x_[1](0)}; }
  Eigen::Vector2d vel() const { return {x_[0](1), x_[1](1)}; }
  Eigen::Vector2d accel() const { return {x_[0](2), x_[1](2)}; }
  double time() const { return t_; }

 private:
  Eigen::Vector3d x_[2];
  Eigen::Matrix3d p_[2];
  double t_ = 0;
};

// State [theta, omega]; innovations and the state angle are wrapped to (-pi, pi].
class AngleFilter {
 public:
  void reset(double t, double theta, double theta_sigma, double omega_sigma);
  void predict(double t, double alpha_sigma);
  void update(double z, double sigma);
  void set_omega(double omega) { x_(1) = omega; }

  double angle() const { return x_(0); }
  double omega() const { return x_(1); }
  double time() const { return t_; }

 private:
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d p_ = Eigen::Matrix2d::Identity();
  double t_ = 0;
};

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace skillscope::world
