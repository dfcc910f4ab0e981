#include "core/world/ball_smoother.h"

#include <Eigen/LU>
#include <algorithm>

namespace skillscope::world {

void BallSmoother::record(double t, const PlanarAccelFilter& predicted,
                          const PlanarAccelFilter& filtered, bool linked, double accel_tau) {
  if (!nodes_.empty() && t <= nodes_.back().t) {
    // A second step at the same time (two cameras with one capture time): the filtered
    // state replaces the node's; a step set by hand cuts its link.
    Node& last = nodes_.back();
    last.filtered = filtered.state();
    last.covariance = filtered.covariance();
    if (!linked) last.linked = false;
    return;
  }
  Node n;
  n.t = t;
  n.filtered = filtered.state();
  n.predicted = predicted.state();
  n.covariance = filtered.covariance();
  n.linked = linked && !nodes_.empty();
  if (n.linked) {
    // C = P_f(k-1) F^T P_p(k)^-1 (P_p is positive definite: it holds the process noise).
    const Node& prev = nodes_.back();
    const Eigen::Matrix3d f = PlanarAccelFilter::transition(t - prev.t, accel_tau);
    n.gain = prev.covariance * f.transpose() * predicted.covariance().inverse();
  } else {
    n.gain.setZero();
  }
  nodes_.push_back(n);
}

void BallSmoother::forget_before(double t) {
  while (nodes_.size() >= 2 && nodes_[1].t <= t) nodes_.pop_front();
}

bool BallSmoother::smoothed(double t, double accel_tau, Eigen::Vector2d& pos,
                            Eigen::Vector2d& vel) const {
  // The last node at or before t.
  const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), t,
                                   [](double v, const Node& n) { return v < n.t; });
  if (it == nodes_.begin()) return false;
  const std::size_t target = static_cast<std::size_t>(it - nodes_.begin()) - 1;
  // Backward from the newest node: the chain restarts at every unlinked node.
  State s = nodes_.back().filtered;
  for (std::size_t k = nodes_.size() - 1; k > target; --k) {
    const Node& next = nodes_[k];
    const Node& here = nodes_[k - 1];
    s = next.linked ? State(here.filtered + next.gain * (s - next.predicted)) : here.filtered;
  }
  const State at = PlanarAccelFilter::transition(t - nodes_[target].t, accel_tau) * s;
  pos = at.row(0).transpose();
  vel = at.row(1).transpose();
  return true;
}

}  // namespace skillscope::world
