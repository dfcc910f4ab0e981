// The two-phase straight ball model (SSL_BallModelStraightTwoPhase): the ball slides at
// acc_slide until its speed falls to k_switch * v0, then rolls at acc_roll to rest.
#pragma once

#include <optional>

namespace skillscope::motion {

struct BallModel {
  double acc_slide = -3.0;  // m/s^2 (negative: deceleration)
  double acc_roll = -0.26;  // m/s^2
  double k_switch = 0.64;   // fraction of the kick speed at which rolling starts

  // Distance travelled t seconds after a kick at speed v0 (stops at rest).
  double distance(double v0, double t) const;
  double speed(double v0, double t) const;
  // Time until rest, and the total distance to rest.
  double time_to_rest(double v0) const;
  double distance_to_rest(double v0) const;
  // Time to cover distance d; nullopt when the ball stops first.
  std::optional<double> time_to_distance(double v0, double d) const;
  // Kick speed so that the ball still moves at v_end after distance d (capped by v_max).
  double kick_speed_for(double d, double v_end, double v_max) const;
};

}  // namespace skillscope::motion
