#include "core/world/kalman_filters.h"

#include <Eigen/Dense>
#include <cmath>

namespace skillscope::world {

double wrap_angle(double a) {
  constexpr double kTwoPi = 2 * M_PI;
  // Angles here are at most a few turns off; std::remainder is slow and needs no loop.
  if (a > M_PI || a <= -M_PI) {
    if (std::abs(a) > 8 * kTwoPi) a = std::remainder(a, kTwoPi);
    while (a > M_PI) a -= kTwoPi;
    while (a <= -M_PI) a += kTwoPi;
  }
  return a;
}

void PlanarVelocityFilter::reset(double t, const Eigen::Vector2d& pos, double pos_sigma,
                                 double vel_sigma, const Eigen::Vector2d& vel) {
  t_ = t;
  for (int a = 0; a < 2; ++a) x_[a] = Axis{pos(a), vel(a), pos_sigma * pos_sigma, 0, vel_sigma * vel_sigma};
}

void PlanarVelocityFilter::predict(double t, double accel_sigma) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  const double q = accel_sigma * accel_sigma;
  const double dt2 = dt * dt;
  for (Axis& x : x_) {
    // F = [1 dt; 0 1], Q = q [dt^4/4 dt^3/2; dt^3/2 dt^2].
    x.p += dt * x.v;
    const double pp = x.pp + 2 * dt * x.pv + dt2 * x.vv + q * dt2 * dt2 / 4;
    const double pv = x.pv + dt * x.vv + q * dt2 * dt / 2;
    x.vv += q * dt2;
    x.pp = pp;
    x.pv = pv;
  }
  t_ = t;
}

double PlanarVelocityFilter::nis(const Eigen::Vector2d& z, double sigma) const {
  double sum = 0;
  for (int a = 0; a < 2; ++a) {
    const double y = z(a) - x_[a].p;
    sum += y * y / (x_[a].pp + sigma * sigma);
  }
  return sum;
}

void PlanarVelocityFilter::update(const Eigen::Vector2d& z, double sigma) {
  const double r = sigma * sigma;
  for (int a = 0; a < 2; ++a) {
    Axis& x = x_[a];
    const double y = z(a) - x.p;
    const double s = x.pp + r;
    const double kp = x.pp / s, kv = x.pv / s;
    x.p += kp * y;
    x.v += kv * y;
    // P - K H P with H = [1 0].
    const double pp = x.pp - kp * x.pp, pv = x.pv - kp * x.pv, vv = x.vv - kv * x.pv;
    x.pp = pp;
    x.pv = pv;
    x.vv = vv;
  }
}

void PlanarVelocityFilter::inflate_velocity(double sigma, double since) {
  // P += G s^2 G^T with G = [since; 1]: the velocity error has moved the position.
  const double q = sigma * sigma;
  for (Axis& x : x_) {
    x.pp += since * since * q;
    x.pv += since * q;
    x.vv += q;
  }
}

void PlanarVelocityFilter::set_velocity(const Eigen::Vector2d& v) {
  x_[0].v = v.x();
  x_[1].v = v.y();
}
void PlanarVelocityFilter::set_position(const Eigen::Vector2d& p) {
  x_[0].p = p.x();
  x_[1].p = p.y();
}

void PlanarAccelFilter::reset(double t, const Eigen::Vector2d& pos, double pos_sigma,
                              double vel_sigma, double acc_sigma) {
  t_ = t;
  for (int a = 0; a < 2; ++a) {
    x_[a] << pos(a), 0, 0;
    p_[a].setZero();
    p_[a].diagonal() << pos_sigma * pos_sigma, vel_sigma * vel_sigma, acc_sigma * acc_sigma;
  }
}

void PlanarAccelFilter::predict(double t, double jerk_sigma, double accel_tau) {
  const double dt = t - t_;
  if (!(dt > 0)) return;
  const double decay = std::exp(-dt / accel_tau);
  const double q = jerk_sigma * jerk_sigma;
  const double h = dt * dt / 2;
  const double d2 = dt * dt, d3 = d2 * dt, d4 = d3 * dt, d5 = d4 * dt;
  for (int a = 0; a < 2; ++a) {
    // x' = F x and P' = F P F^T + Q with F = [1 dt dt^2/2; 0 1 dt; 0 0 decay], written out
    // on the six distinct entries of the symmetric P (this runs for every detection).
    Eigen::Vector3d& x = x_[a];
    x(0) += dt * x(1) + h * x(2);
    x(1) += dt * x(2);
    x(2) *= decay;
    Eigen::Matrix3d& p = p_[a];
    const double p00 = p(0, 0), p01 = p(0, 1), p02 = p(0, 2), p11 = p(1, 1), p12 = p(1, 2), p22 = p(2, 2);
    // Rows of F P: r0 = P0 + dt P1 + h P2, r1 = P1 + dt P2 (r2 = decay P2 is folded in).
    const double r00 = p00 + dt * p01 + h * p02, r01 = p01 + dt * p11 + h * p12, r02 = p02 + dt * p12 + h * p22;
    const double r11 = p11 + dt * p12, r12 = p12 + dt * p22;
    const double n00 = r00 + dt * r01 + h * r02 + q * d5 / 20;
    const double n01 = r01 + dt * r02 + q * d4 / 8;
    const double n02 = decay * r02 + q * d3 / 6;
    const double n11 = r11 + dt * r12 + q * d3 / 3;
    const double n12 = decay * r12 + q * d2 / 2;
    const double n22 = decay * decay * p22 + q * dt;
    p << n00, n01, n02, n01, n11, n12, n02, n12, n22;
  }
  t_ = t;
}

Eigen::Vector2d PlanarAccelFilter::predicted_pos(double t) const {
  const double dt = std::max(0.0, t - t_);
  return pos() + dt * vel() + 0.5 * dt * dt * accel();
}

double PlanarAccelFilter::nis(const Eigen::Vector2d& z, double sigma) const {
  double sum = 0;
  for (int a = 0; a < 2; ++a) {
    const double y = z(a) - x_[a](0);
    sum += y * y / (p_[a](0, 0) + sigma * sigma);
  }
  return sum;
}

void PlanarAccelFilter::update(const Eigen::Vector2d& z, double sigma) {
  for (int a = 0; a < 2; ++a) {
    const double y = z(a) - x_[a](0);
    const double s = p_[a](0, 0) + sigma * sigma;
    const Eigen::Vector3d k = p_[a].col(0) / s;
    x_[a] += k * y;
    const Eigen::Matrix3d np = p_[a] - k * p_[a].row(0);
    p_[a] = 0.5 * (np + np.transpose());
  }
}

void PlanarAccelFilter::inflate_velocity(double sigma, double since, double acc_sigma) {
  const double q = sigma * sigma;
  for (int a = 0; a < 2; ++a) {
    p_[a](0, 0) += since * since * q;
    p_[a](0, 1) += since * q;
    p_[a](1, 0) += since * q;
    p_[a](1, 1) += q;
    x_[a](2) = 0;
    p_[a].row(2).setZero();
    p_[a].col(2).setZero();
    p_[a](2, 2) = acc_sigma * acc_sigma;
  }
}

void PlanarAccelFilter::set_velocity(const Eigen::Vector2d& v) {
  x_[0](1) = v.x();
  x_[1](1) = v.y();
}
void PlanarAccelFilter::set_acceleration(const Eigen::Vector2d& acc) {
  x_[0](2) = acc.x();
  x_[1](2) = acc.y();
}
void PlanarAccelFilter::set_position(const Eigen::Vector2d& p) {
  x_[0](0) = p.x();
  x_[1](0) = p.y();
}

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
  // P' = F P F^T + Q with F = [1 dt; 0 1], written out.
  const double p00 = p_(0, 0), p01 = p_(0, 1), p11 = p_(1, 1);
  const double n00 = p00 + 2 * dt * p01 + dt2 * p11 + q * dt2 * dt2 / 4;
  const double n01 = p01 + dt * p11 + q * dt2 * dt / 2;
  const double n11 = p11 + q * dt2;
  p_ << n00, n01, n01, n11;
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
