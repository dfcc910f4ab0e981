// Field dimensions in metres, from geometry packets or documented defaults.
#pragma once

#include <Eigen/Core>

namespace skillscope::world {

struct FieldGeometry {
  enum class DefenseShape { kRectangle, kQuarterCircles };
  // Where the numbers came from: a defaults factory, a current (type 4) or a legacy
  // (type 2) geometry packet.
  enum class Origin { kDefault, kPacket, kLegacyPacket };

  double length = 9.0;  // goal line to goal line, m
  double width = 6.0;   // touch line to touch line, m
  double goal_width = 1.0;
  double goal_depth = 0.18;
  double boundary_width = 0.3;  // outside the lines
  DefenseShape defense_shape = DefenseShape::kRectangle;
  double penalty_area_depth = 1.0;  // kRectangle (for kQuarterCircles: radius)
  double penalty_area_width = 2.0;  // kRectangle (for kQuarterCircles: 2 r + stretch)
  double defense_radius = 1.0;      // kQuarterCircles
  double defense_stretch = 0.5;     // kQuarterCircles
  double center_circle_radius = 0.5;
  double line_thickness = 0.01;
  double ball_radius = 0.0215;
  double max_robot_radius = 0.09;
  bool from_packet = false;  // false while the defaults below are in use
  Origin origin = Origin::kDefault;

  // Division B since 2018: 9 x 6 m, goal 1 m, 1 x 2 m penalty area.
  static FieldGeometry division_b();
  // Division A since 2018: 12 x 9 m, goal 1.8 m, 1.8 x 3.6 m penalty area.
  static FieldGeometry division_a();
  // RoboCup 2015 (the paper's year): 9 x 6 m, quarter-circle defence areas r = 1 m.
  static FieldGeometry division_a_2015();

  bool inside(const Eigen::Vector2d& p, double margin = 0) const {
    return p.x() >= -length / 2 - margin && p.x() <= length / 2 + margin &&
           p.y() >= -width / 2 - margin && p.y() <= width / 2 + margin;
  }
  // Centre of the goal on the positive (+1) or negative (-1) x side.
  Eigen::Vector2d goal_center(int side) const { return {side * length / 2, 0.0}; }
  // True when p lies in the defence (penalty) area on the given side (+1 or -1).
  bool in_defense_area(const Eigen::Vector2d& p, int side, double margin = 0) const;

  bool operator==(const FieldGeometry&) const = default;
};

}  // namespace skillscope::world
