#include "core/world/field_geometry.h"

namespace skillscope::world {

FieldGeometry FieldGeometry::division_b() { return FieldGeometry{}; }

FieldGeometry FieldGeometry::division_a() {
  FieldGeometry f;
  f.length = 12.0;
  f.width = 9.0;
  f.goal_width = 1.8;
  f.penalty_area_depth = 1.8;
  f.penalty_area_width = 3.6;
  return f;
}

FieldGeometry FieldGeometry::division_a_2015() {
  FieldGeometry f;
  f.length = 9.0;
  f.width = 6.0;
  f.goal_width = 1.0;
  f.boundary_width = 0.25;
  f.defense_shape = DefenseShape::kQuarterCircles;
  f.defense_radius = 1.0;
  f.defense_stretch = 0.5;
  return f;
}

}  // namespace skillscope::world
