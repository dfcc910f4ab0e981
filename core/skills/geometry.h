// Small 2D helpers for the skills: angles, segments, discs.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/angles.h"

namespace skillscope::skills {

using Vec2 = Eigen::Vector2d;

using skillscope::wrap_angle;  // core/common/angles.h
inline double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }
inline Vec2 unit_vector(double angle) { return {std::cos(angle), std::sin(angle)}; }
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Unit vector of v, or `fallback` when v is (nearly) zero.
inline Vec2 unit_or(const Vec2& v, const Vec2& fallback) {
  const double n = v.norm();
  return n > 1e-12 ? Vec2(v / n) : fallback;
}

// Point of segment [a, b] closest to p.
inline Vec2 closest_on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 < 1e-18) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

inline double segment_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  return (closest_on_segment(a, b, p) - p).norm();
}

// The point p expressed in the frame of a robot at `origin` facing `heading` (x forward).
inline Vec2 to_robot_frame(const Vec2& origin, double heading, const Vec2& p) {
  const Vec2 d = p - origin;
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

inline double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace skillscope::skills
