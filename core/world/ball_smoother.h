// Fixed-lag smoothing of one ball track (Rauch-Tung-Striebel over its filter's steps): a
// log is not live, so the ball at t may use the detections that came after t.
#pragma once

#include <deque>

#include <Eigen/Core>

#include "core/world/kalman_filters.h"

namespace skillscope::world {

class BallSmoother {
 public:
  // Records the track's filter at time t: `predicted` is its mean and covariance after the
  // prediction to t, before the update (the same as `filtered` for a step without a
  // detection). `linked` says the prediction followed from the previous record by the
  // filter's model alone; false where the state was set by hand (a new track, a kick or
  // bounce that forgot the acceleration, friction stopping the ball, a ball under a robot):
  // the smoother never carries information across such a step.
  void record(double t, const PlanarAccelFilter& predicted, const PlanarAccelFilter& filtered,
              bool linked, double accel_tau);
  // Forgets records before t, keeping the last one at or before it.
  void forget_before(double t);
  void clear() { nodes_.clear(); }
  bool empty() const { return nodes_.empty(); }

  // The smoothed position and velocity at t given every record: the smoothed state of the
  // last record at or before t, its mean predicted to t. False (outputs untouched) when no
  // record lies at or before t.
  bool smoothed(double t, double accel_tau, Eigen::Vector2d& pos, Eigen::Vector2d& vel) const;

 private:
  using State = Eigen::Matrix<double, 3, 2>;  // [p, v, a] per axis, one axis per column
  struct Node {
    double t = 0;
    State filtered, predicted;
    Eigen::Matrix3d covariance;  // filtered, one axis
    // RTS gain of the previous node toward this one: x_s(k-1) = x_f(k-1) + gain (x_s(k) -
    // x_p(k)); unused when the node is not linked.
    Eigen::Matrix3d gain;
    bool linked = false;
  };
  std::deque<Node> nodes_;
};

}  // namespace skillscope::world
