#include "core/world/field_geometry.h"

#include <algorithm>
#include <cmath>

namespace skillscope::world {

FieldGeometry FieldGeometry::division_b() {
  FieldGeometry f;
  f.length = 9.0;
  f.width = 6.0;
  f.goal_width = 1.0;
  f.goal_depth = 0.18;
  f.boundary_width = 0.3;
  f.defense_shape = DefenseShape::kRectangle;
  f.penalty_area_depth = 1.0;
  f.penalty_area_width = 2.0;
  f.center_circle_radius = 0.5;
  return f;
}

FieldGeometry FieldGeometry::division_a() {
  FieldGeometry f;
  f.length = 12.0;
  f.width = 9.0;
  f.goal_width = 1.8;
  f.goal_depth = 0.18;
  f.boundary_width = 0.3;
  f.defense_shape = DefenseShape::kRectangle;
  f.penalty_area_depth = 1.8;
  f.penalty_area_width = 3.6;
  f.center_circle_radius = 0.5;
  return f;
}

FieldGeometry FieldGeometry::division_a_2015() {
  FieldGeometry f;
  f.length = 9.0;
  f.width = 6.0;
  f.goal_width = 1.0;
  f.goal_depth = 0.18;
  f.boundary_width = 0.25;  // legacy geometry of 2015: 250 mm plus a 425 mm referee walkway
  f.defense_shape = DefenseShape::kQuarterCircles;
  f.defense_radius = 1.0;
  f.defense_stretch = 0.5;
  f.penalty_area_depth = 1.0;
  f.penalty_area_width = 2.5;
  f.center_circle_radius = 0.5;
  return f;
}

bool FieldGeometry::in_defense_area(const Eigen::Vector2d& p, int side, double margin) const {
  const double goal_x = side * length / 2;
  const double dx = std::abs(goal_x - p.x());  // distance in from the goal line
  if ((side > 0 && p.x() > goal_x + margin) || (side < 0 && p.x() < goal_x - margin)) return false;
  if (defense_shape == DefenseShape::kRectangle) {
    return dx <= penalty_area_depth + margin && std::abs(p.y()) <= penalty_area_width / 2 + margin;
  }
  // Two quarter circles centred at (goal_x, +-stretch/2), joined by a straight stretch.
  const double half = defense_stretch / 2;
  const double ey = std::max(0.0, std::abs(p.y()) - half);
  return std::hypot(dx, ey) <= defense_radius + margin;
}

}  // namespace skillscope::world
