// Box2D bodies of the simulator (internal to core/sim; no public header includes Box2D).
// Box2D 2.4's tolerances are compile-time constants tuned for objects of about 1 unit
// (linear slop 5 mm, polygon skin 10 mm at 1 unit = 1 m): far too coarse for a 21.5 mm
// ball. So Box2D runs in decimetres: kUnitsPerMetre = 10 makes the slop 0.5 mm and the
// skin 1 mm, and the polygons are inset by the skin so their true outline is the robot's.
#pragma once

#include <box2d/box2d.h>

#include <Eigen/Core>

#include "core/sim/sim_config.h"
#include "core/world/field_geometry.h"

namespace skillscope::sim::detail {

inline constexpr double kUnitsPerMetre = 10.0;

inline b2Vec2 to_b2(const Eigen::Vector2d& p) {
  return b2Vec2(static_cast<float>(p.x() * kUnitsPerMetre),
                static_cast<float>(p.y() * kUnitsPerMetre));
}
inline Eigen::Vector2d from_b2(const b2Vec2& v) {
  return {static_cast<double>(v.x) / kUnitsPerMetre, static_cast<double>(v.y) / kUnitsPerMetre};
}

// What a fixture belongs to, stored in its user data.
enum class BodyKind : std::uintptr_t { kWall = 1, kBall = 2, kRobotBase = 16 };
inline std::uintptr_t robot_tag(std::size_t index) {
  return static_cast<std::uintptr_t>(BodyKind::kRobotBase) + index;
}

b2Body* create_walls(b2World& world, const world::FieldGeometry& field);
b2Body* create_ball(b2World& world, const Eigen::Vector2d& pos, const BallParams& p);
// A disc with a flat front: two convex polygons (front half with the face, back half).
b2Body* create_robot(b2World& world, std::size_t index, const Eigen::Vector2d& pos, double heading,
                     const RobotParams& p);

// Sets restitution and friction per pair of body kinds and reports ball-robot touches.
class ContactRules : public b2ContactListener {
 public:
  explicit ContactRules(const SimParams& p) : p_(p) {}
  void PreSolve(b2Contact* contact, const b2Manifold* old_manifold) override;
  void BeginContact(b2Contact* contact) override;
  // Sums the normal impulses between the ball and each robot's face (front fixture).
  void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override;
  // Normal impulse (kg m/s) the ball got from the robot's face since the last call, per
  // robot index; resets the sums.
  std::vector<double> take_face_impulses();
  // Robot indices whose body began touching the ball since the last call.
  std::vector<std::size_t> take_touches();
  // Whether each robot's dribbler runs (its bar damps the ball's bounce off the front).
  void set_dribbler(std::size_t robot, bool on) {
    if (robot >= dribbler_on_.size()) dribbler_on_.resize(robot + 1, false);
    dribbler_on_[robot] = on;
  }

 private:
  const SimParams& p_;
  std::vector<bool> dribbler_on_;
  std::vector<std::size_t> touches_;
  std::vector<double> face_impulse_;
};

}  // namespace skillscope::sim::detail
