#include "core/world/kalman_filters.h"

#include <algorithm>
#include <cmath>

namespace skillscope::world {

void PlanarVelocityFilter::reset(double t, const Eigen::Vector2d& pos, double pos_sigma,
                                 double vel_sigma, const Eigen::Vector2d& vel) {
  t_ = t;
  for (int a = 0; a < 2; ++a) {
    p_[a] = pos(a);
    v_[a] = vel(a);
  }
  pp_ = pos_sigma * pos_sigma;
  pv_ = 0;
  vv_ = vel_sigma * vel_sigma;
}

void PlanarVelocityFilter::inflate_velocity(double sigma, double since) {
  // P += G s^2 G^T with G = [since; 1]: the velocity error has moved the position.
  const double q = sigma * sigma;
  pp_ += since * since * q;
  pv_ += since * q;
  vv_ += q;
}

void PlanarVelocityFilter::set_velocity(const Eigen::Vector2d& v) {
  v_[0] = v.x();
  v_[1] = v.y();
}
void PlanarVelocityFilter::set_position(const Eigen::Vector2d& p) {
  p_[0] = p.x();
  p_[1] = p.y();
}

void PlanarAccelFilter::reset(double t, const Eigen::Vector2d& pos, double pos_sigma,
                              double vel_sigma, double acc_sigma) {
  t_ = t;
  for (int a = 0; a < 2; ++a) x_[a] = Axis{pos(a), 0, 0};
  p00_ = pos_sigma * pos_sigma;
  p11_ = vel_sigma * vel_sigma;
  p22_ = acc_sigma * acc_sigma;
  p01_ = p02_ = p12_ = 0;
}

void PlanarAccelFilter::predict(double t, double jerk_sigma, double accel_tau) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  const double decay = std::exp(-dt / accel_tau);
  const double q = jerk_sigma * jerk_sigma;
  const double h = dt * dt / 2;
  const double d2 = dt * dt, d3 = d2 * dt, d4 = d3 * dt, d5 = d4 * dt;
  // x' = F x and P' = F P F^T + Q with F = [1 dt dt^2/2; 0 1 dt; 0 0 decay], written out
  // on the six distinct entries of the symmetric P (this runs for every detection).
  for (Axis& x : x_) {
    x.p += dt * x.v + h * x.a;
    x.v += dt * x.a;
    x.a *= decay;
  }
  // Rows of F P: r0 = P0 + dt P1 + h P2, r1 = P1 + dt P2 (r2 = decay P2 is folded in).
  const double r00 = p00_ + dt * p01_ + h * p02_, r01 = p01_ + dt * p11_ + h * p12_,
               r02 = p02_ + dt * p12_ + h * p22_;
  const double r11 = p11_ + dt * p12_, r12 = p12_ + dt * p22_;
  p00_ = r00 + dt * r01 + h * r02 + q * d5 / 20;
  p01_ = r01 + dt * r02 + q * d4 / 8;
  p02_ = decay * r02 + q * d3 / 6;
  p11_ = r11 + dt * r12 + q * d3 / 3;
  p12_ = decay * r12 + q * d2 / 2;
  p22_ = decay * decay * p22_ + q * dt;
  t_ = t;
}

double PlanarAccelFilter::nis(const Eigen::Vector2d& z, double sigma) const {
  double sum = 0;
  for (int a = 0; a < 2; ++a) {
    const double y = z(a) - x_[a].p;
    sum += y * y / (p00_ + sigma * sigma);
  }
  return sum;
}

void PlanarAccelFilter::update(const Eigen::Vector2d& z, double sigma) {
  const double s = p00_ + sigma * sigma;
  const double k0 = p00_ / s, k1 = p01_ / s, k2 = p02_ / s;
  for (int a = 0; a < 2; ++a) {
    const double y = z(a) - x_[a].p;
    x_[a].p += k0 * y;
    x_[a].v += k1 * y;
    x_[a].a += k2 * y;
  }
  // P - K P.row(0), symmetrised: each off-diagonal entry is the mean of its two
  // (mathematically equal) computations, which keeps rounding from skewing P.
  const double n00 = p00_ - k0 * p00_;
  const double n01 = 0.5 * ((p01_ - k0 * p01_) + (p01_ - k1 * p00_));
  const double n02 = 0.5 * ((p02_ - k0 * p02_) + (p02_ - k2 * p00_));
  const double n11 = p11_ - k1 * p01_;
  const double n12 = 0.5 * ((p12_ - k1 * p02_) + (p12_ - k2 * p01_));
  const double n22 = p22_ - k2 * p02_;
  p00_ = n00;
  p01_ = n01;
  p02_ = n02;
  p11_ = n11;
  p12_ = n12;
  p22_ = n22;
}

void PlanarAccelFilter::inflate_velocity(double sigma, double since, double acc_sigma) {
  const double q = sigma * sigma;
  p00_ += since * since * q;
  p01_ += since * q;
  p11_ += q;
  for (Axis& x : x_) x.a = 0;
  p02_ = p12_ = 0;
  p22_ = acc_sigma * acc_sigma;
}

Eigen::Matrix<double, 3, 2> PlanarAccelFilter::state() const {
  Eigen::Matrix<double, 3, 2> s;
  for (int a = 0; a < 2; ++a) s.col(a) << x_[a].p, x_[a].v, x_[a].a;
  return s;
}

Eigen::Matrix3d PlanarAccelFilter::covariance() const {
  Eigen::Matrix3d p;
  p << p00_, p01_, p02_, p01_, p11_, p12_, p02_, p12_, p22_;
  return p;
}

Eigen::Matrix3d PlanarAccelFilter::transition(double dt, double accel_tau) {
  Eigen::Matrix3d f;
  f << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, std::exp(-dt / accel_tau);
  return f;
}

void PlanarAccelFilter::set_velocity(const Eigen::Vector2d& v) {
  x_[0].v = v.x();
  x_[1].v = v.y();
}
void PlanarAccelFilter::set_acceleration(const Eigen::Vector2d& acc) {
  x_[0].a = acc.x();
  x_[1].a = acc.y();
}
void PlanarAccelFilter::set_position(const Eigen::Vector2d& p) {
  x_[0].p = p.x();
  x_[1].p = p.y();
}

void AngleFilter::reset(double t, double theta, double theta_sigma, double omega_sigma) {
  t_ = t;
  theta_ = wrap_angle(theta);
  omega_ = 0;
  p00_ = theta_sigma * theta_sigma;
  p01_ = 0;
  p11_ = omega_sigma * omega_sigma;
}

}  // namespace skillscope::world
