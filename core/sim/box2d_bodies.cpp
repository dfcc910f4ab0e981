#include "core/sim/box2d_bodies.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/angles.h"

namespace skillscope::sim::detail {
namespace {

b2FixtureDef fixture(const b2Shape* shape, std::uintptr_t tag) {
  b2FixtureDef def;
  def.shape = shape;
  def.density = 1.0f;  // masses are set explicitly afterwards
  def.friction = 0.0f;
  def.restitution = 0.0f;
  // Box2D's default (1 unit/s) would be 10 cm/s here: keep bounces down to 1 cm/s.
  def.restitutionThreshold = static_cast<float>(0.01 * kUnitsPerMetre);
  def.userData.pointer = tag;
  return def;
}

std::uintptr_t tag_of(b2Fixture* f) { return f->GetUserData().pointer; }
bool is_robot(std::uintptr_t t) { return t >= static_cast<std::uintptr_t>(BodyKind::kRobotBase); }
bool is_ball(std::uintptr_t t) { return t == static_cast<std::uintptr_t>(BodyKind::kBall); }
bool is_wall(std::uintptr_t t) { return t == static_cast<std::uintptr_t>(BodyKind::kWall); }
// The front polygon (with the face) is the robot's first fixture; Box2D lists fixtures
// newest first, so it is the one with no next fixture.
bool is_front(b2Fixture* f) { return f->GetNext() == nullptr; }

b2Vec2 polar(double r, double a) {
  return b2Vec2(static_cast<float>(r * std::cos(a) * kUnitsPerMetre),
                static_cast<float>(r * std::sin(a) * kUnitsPerMetre));
}
}  // namespace

b2Body* create_walls(b2World& world, const world::FieldGeometry& field) {
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = world.CreateBody(&def);
  const double hx = field.length / 2 + field.boundary_width;
  const double hy = field.width / 2 + field.boundary_width;
  const Eigen::Vector2d c[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  for (int i = 0; i < 4; ++i) {
    b2EdgeShape edge;
    edge.SetTwoSided(to_b2(c[i]), to_b2(c[(i + 1) % 4]));
    const b2FixtureDef fd = fixture(&edge, static_cast<std::uintptr_t>(BodyKind::kWall));
    body->CreateFixture(&fd);
  }
  return body;
}

b2Body* create_ball(b2World& world, const Eigen::Vector2d& pos, const BallParams& p) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(pos);
  def.bullet = true;         // continuous collision against the thin robot faces
  def.fixedRotation = true;  // spin is modelled by the ball phase, not by Box2D
  b2Body* body = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(p.radius * kUnitsPerMetre);
  const b2FixtureDef fd = fixture(&circle, static_cast<std::uintptr_t>(BodyKind::kBall));
  body->CreateFixture(&fd);
  b2MassData mass;
  mass.mass = static_cast<float>(p.mass);
  mass.center = b2Vec2(0, 0);
  mass.I = 0;
  body->SetMassData(&mass);
  return body;
}

b2Body* create_robot(b2World& world, std::size_t index, const Eigen::Vector2d& pos, double heading,
                     const RobotParams& p) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(pos);
  def.angle = static_cast<float>(heading);
  b2Body* body = world.CreateBody(&def);

  // Box2D adds a skin of b2_polygonRadius around polygons: inset the outline by it.
  const double skin = b2_polygonRadius / kUnitsPerMetre;
  const double r = p.radius - skin;
  const double face = p.face_distance - skin;
  const double corner = std::acos(face / r);  // angle of the face's corners
  const double front_angles[6] = {-kPi / 2, -(kPi / 2 + corner) / 2, -corner,
                                  corner,   (kPi / 2 + corner) / 2,  kPi / 2};
  b2Vec2 front[6];
  for (int i = 0; i < 6; ++i) front[i] = polar(r, front_angles[i]);
  b2Vec2 back[8];
  for (int i = 0; i < 8; ++i) back[i] = polar(r, kPi / 2 + kPi * i / 7.0);

  const std::uintptr_t tag = robot_tag(index);
  b2PolygonShape front_shape, back_shape;
  front_shape.Set(front, 6);
  back_shape.Set(back, 8);
  b2FixtureDef fd = fixture(&front_shape, tag);
  body->CreateFixture(&fd);
  fd = fixture(&back_shape, tag);
  body->CreateFixture(&fd);

  b2MassData mass;
  mass.mass = static_cast<float>(p.mass);
  mass.center = b2Vec2(0, 0);
  mass.I = static_cast<float>(0.5 * p.mass * std::pow(p.radius * kUnitsPerMetre, 2));
  body->SetMassData(&mass);
  return body;
}

void ContactRules::PreSolve(b2Contact* contact, const b2Manifold*) {
  const std::uintptr_t a = tag_of(contact->GetFixtureA()), b = tag_of(contact->GetFixtureB());
  const bool ball = is_ball(a) || is_ball(b);
  const bool robot_a = is_robot(a), robot_b = is_robot(b);
  if (ball && (is_wall(a) || is_wall(b))) {
    contact->SetRestitution(static_cast<float>(p_.ball.restitution_wall));
    contact->SetFriction(0.0f);
  } else if (ball) {
    const std::uintptr_t robot = robot_a ? a : b;
    const std::size_t index = robot - static_cast<std::uintptr_t>(BodyKind::kRobotBase);
    const bool front = is_front(robot_a ? contact->GetFixtureA() : contact->GetFixtureB());
    const bool damped = front && index < dribbler_on_.size() && dribbler_on_[index];
    contact->SetRestitution(
        static_cast<float>(damped ? p_.dribbler.restitution : p_.ball.restitution_robot));
    contact->SetFriction(0.0f);  // sideways grip on the ball is the dribbler model's
  } else if (robot_a && robot_b) {
    contact->SetRestitution(0.0f);
    contact->SetFriction(static_cast<float>(p_.robot.friction_robot));
  } else {
    contact->SetRestitution(0.0f);
    contact->SetFriction(0.0f);
  }
}

void ContactRules::BeginContact(b2Contact* contact) {
  const std::uintptr_t a = tag_of(contact->GetFixtureA()), b = tag_of(contact->GetFixtureB());
  const std::uintptr_t base = static_cast<std::uintptr_t>(BodyKind::kRobotBase);
  if (is_ball(a) && is_robot(b)) touches_.push_back(b - base);
  if (is_ball(b) && is_robot(a)) touches_.push_back(a - base);
}

void ContactRules::PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) {
  b2Fixture* fa = contact->GetFixtureA();
  b2Fixture* fb = contact->GetFixtureB();
  const std::uintptr_t a = tag_of(fa), b = tag_of(fb);
  b2Fixture* robot = is_ball(a) && is_robot(b) ? fb : is_ball(b) && is_robot(a) ? fa : nullptr;
  if (robot == nullptr || !is_front(robot)) return;
  const std::size_t index = tag_of(robot) - static_cast<std::uintptr_t>(BodyKind::kRobotBase);
  if (index >= face_impulse_.size()) face_impulse_.resize(index + 1, 0.0);
  double sum = 0;
  for (int i = 0; i < impulse->count; ++i) sum += impulse->normalImpulses[i];
  face_impulse_[index] += sum / kUnitsPerMetre;  // Box2D runs in decimetres
}

std::vector<double> ContactRules::take_face_impulses() {
  std::vector<double> out = face_impulse_;
  std::fill(face_impulse_.begin(), face_impulse_.end(), 0.0);
  return out;
}

std::vector<std::size_t> ContactRules::take_touches() {
  std::vector<std::size_t> out;
  out.swap(touches_);
  return out;
}

}  // namespace skillscope::sim::detail
