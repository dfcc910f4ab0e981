#include "core/world/kalman_filters.h"

#include <Eigen/Dense>
#include <cmath>

namespace skillscope::world {

double wrap_angle(double a) {
  a = std::remainder(a, 2 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2 * M_PI : a;
}

void PlanarVelocityFilter::reset(double t, const Eigen::Vector2d& pos, double pos_sigma,
                                 double vel_sigma, const Eigen::Vector2d& vel) {
  t_ = t;
  x_ << pos, vel;
  p_.setZero();
  p_.diagonal() << pos_sigma * pos_sigma, pos_sigma * pos_sigma, vel_sigma * vel_sigma,
      vel_sigma * vel_sigma;
}

void PlanarVelocityFilter::predict(double t, double accel_sigma, const Eigen::Vector2d& accel) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  // x' = F x + G a, with F = [I dt I; 0 I], G = [dt^2/2 I; dt I].
  x_.head<2>() += dt * x_.tail<2>() + 0.5 * dt * dt * accel;
  x_.tail<2>() += dt * accel;
  // P' = F P F^T + Q, written out per 2x2 block; the axes are independent in F.
  const Eigen::Matrix2d pp = p_.topLeftCorner<2, 2>();
  const Eigen::Matrix2d pv = p_.topRightCorner<2, 2>();
  const Eigen::Matrix2d vv = p_.bottomRightCorner<2, 2>();
  const double q = accel_sigma * accel_sigma;
  const double dt2 = dt * dt;
  const Eigen::Matrix2d i2 = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d npv = pv + dt * vv + q * dt2 * dt / 2 * i2;
  p_.topLeftCorner<2, 2>() = pp + dt * (pv + pv.transpose()) + dt2 * vv + q * dt2 * dt2 / 4 * i2;
  p_.topRightCorner<2, 2>() = npv;
  p_.bottomLeftCorner<2, 2>() = npv.transpose();
  p_.bottomRightCorner<2, 2>() = vv + q * dt2 * i2;
  t_ = t;
}

double PlanarVelocityFilter::nis(const Eigen::Vector2d& z, double sigma) const {
  const Eigen::Vector2d y = z - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + sigma * sigma * Eigen::Matrix2d::Identity();
  return y.dot(s.inverse() * y);
}

void PlanarVelocityFilter::update(const Eigen::Vector2d& z, double sigma) {
  // H = [I 0]: S = P_pp + R, K = P H^T S^-1 = P.leftCols<2>() S^-1.
  const Eigen::Vector2d y = z - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + sigma * sigma * Eigen::Matrix2d::Identity();
  const Eigen::Matrix<double, 4, 2> k = p_.leftCols<2>() * s.inverse();
  x_ += k * y;
  // Joseph-free form is fine at this size; symmetrise against round-off drift.
  const Eigen::Matrix4d np = p_ - k * p_.topRows<2>();
  p_ = 0.5 * (np + np.transpose());
}

void PlanarVelocityFilter::inflate_velocity(double sigma) {
  p_(2, 2) += sigma * sigma;
  p_(3, 3) += sigma * sigma;
}

void PlanarVelocityFilter::set_velocity(const Eigen::Vector2d& v) { x_.tail<2>() = v; }
void PlanarVelocityFilter::set_position(const Eigen::Vector2d& p) { x_.head<2>() = p; }

void AngleFilter::reset(double t, double theta, double theta_sigma, double omega_sigma) {
  t_ = t;
  x_ << wrap_angle(theta), 0;
  p_.setZero();
  p_.diagonal() << theta_sigma * theta_sigma, omega_sigma * omega_sigma;
}

void AngleFilter::predict(double t, double alpha_sigma) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  x_(0) = wrap_angle(x_(0) + dt * x_(1));
  const double q = alpha_sigma * alpha_sigma;
  const double dt2 = dt * dt;
  Eigen::Matrix2d f;
  f << 1, dt, 0, 1;
  Eigen::Matrix2d qm;
  qm << dt2 * dt2 / 4, dt2 * dt / 2, dt2 * dt / 2, dt2;
  p_ = f * p_ * f.transpose() + q * qm;
  t_ = t;
}

void AngleFilter::update(double z, double sigma) {
  const double y = wrap_angle(z - x_(0));
  const double s = p_(0, 0) + sigma * sigma;
  const Eigen::Vector2d k = p_.col(0) / s;
  x_ += k * y;
  x_(0) = wrap_angle(x_(0));
  const Eigen::Matrix2d np = p_ - k * p_.row(0);
  p_ = 0.5 * (np + np.transpose());
}

}  // namespace skillscope::world
