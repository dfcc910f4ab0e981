// Small fixed-size Kalman filters: constant velocity in the plane, and a wrapped angle.
#pragma once

#include <Eigen/Core>

namespace skillscope::world {

// State [x, y, vx, vy]; discrete white-noise acceleration model; time in seconds.
class PlanarVelocityFilter {
 public:
  void reset(double t, const Eigen::Vector2d& pos, double pos_sigma, double vel_sigma,
             const Eigen::Vector2d& vel = Eigen::Vector2d::Zero());
  // Advances to time t (nothing when t is not later) with a constant known acceleration
  // `accel` over the step and random acceleration of standard deviation accel_sigma.
  void predict(double t, double accel_sigma, const Eigen::Vector2d& accel = Eigen::Vector2d::Zero());
  // Normalised innovation squared of a position measurement with noise sigma.
  double nis(const Eigen::Vector2d& z, double sigma) const;
  void update(const Eigen::Vector2d& z, double sigma);
  // Adds variance to the velocity (a kick or collision the model cannot foresee).
  void inflate_velocity(double sigma);
  // Sets the velocity, keeping positions; used when a track stops extrapolating.
  void set_velocity(const Eigen::Vector2d& v);
  void set_position(const Eigen::Vector2d& p);

  Eigen::Vector2d pos() const { return x_.head<2>(); }
  Eigen::Vector2d vel() const { return x_.tail<2>(); }
  double time() const { return t_; }
  const Eigen::Matrix4d& covariance() const { return p_; }

 private:
  Eigen::Vector4d x_ = Eigen::Vector4d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Identity();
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
