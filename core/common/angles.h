// Angles: pi, degrees, and wrapping to (-pi, pi]. The one definition for the whole engine.
#pragma once

#include <cmath>
#include <numbers>

namespace skillscope {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2 * std::numbers::pi;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

constexpr double deg_to_rad(double degrees) { return degrees * kRadiansPerDegree; }

// Wraps an angle outside (-pi, pi] back into it (exactly: std::remainder is exact).
double wrap_angle_slow(double a);

// Wraps to (-pi, pi]. Inline: it runs on every heading prediction and skill step, and
// almost every angle is already in range, where it returns `a` unchanged.
inline double wrap_angle(double a) {
  if (a > kPi || a <= -kPi) return wrap_angle_slow(a);
  return a;
}

}  // namespace skillscope
