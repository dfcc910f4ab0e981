#include "core/sim/sim_world.h"

#include <algorithm>
#include <cmath>

#include "core/sim/ball_dynamics.h"
#include "core/sim/box2d_bodies.h"
#include "core/sim/motion_controller.h"

namespace skillscope::sim {

using detail::from_b2;
using detail::to_b2;

const char* ball_event_name(BallEventKind k) {
  switch (k) {
    case BallEventKind::kTouch: return "touch";
    case BallEventKind::kKick: return "kick";
    case BallEventKind::kDribbleStart: return "dribble_start";
    case BallEventKind::kDribbleEnd: return "dribble_end";
  }
  return "unknown";
}

namespace {
struct SimRobot {
  RobotId ref;
  b2Body* body = nullptr;
  RobotCommand cmd;
  std::optional<double> v_max, a_max;  // the robot's own limits (set_robot_limits)
  double last_kick = -1e9;
  bool dribbling = false;  // ball in the zone of the running dribbler during the last step
  double face_pressed =
      0;  // m/s^2: the face's normal force on the ball in the last step, per unit ball mass
};

Eigen::Vector2d scaled_down(const b2Vec2& v) { return from_b2(v); }
}  // namespace

struct SimWorld::Impl {
  SimParams params;
  world::FieldGeometry field;
  b2World world{b2Vec2(0, 0)};
  detail::ContactRules rules{params};
  b2Body* ball = nullptr;
  BallPhase phase;
  std::vector<SimRobot> robots;
  std::vector<BallEvent> events;
  world::RefereeState referee;
  Timestamp t0;
  std::uint64_t steps = 0;

  Impl(const SimParams& p, const world::FieldGeometry& f) : params(p), field(f) {
    world.SetAllowSleeping(false);
    world.SetContactListener(&rules);
    detail::create_walls(world, field);
    ball = detail::create_ball(world, Eigen::Vector2d::Zero(), params.ball);
  }

  double time() const { return static_cast<double>(steps) * params.physics_dt; }

  RobotKinematics kinematics(const SimRobot& r) const {
    RobotKinematics k;
    k.pos = from_b2(r.body->GetPosition());
    k.heading = wrap_angle(r.body->GetAngle());
    k.vel = scaled_down(r.body->GetLinearVelocity());
    k.omega = r.body->GetAngularVelocity();
    return k;
  }

  MotionLimits limits_for(const SimRobot& r) const {
    const RobotParams& rp = params.robot;
    MotionLimits l{r.v_max.value_or(rp.v_max), r.a_max.value_or(rp.a_max), rp.omega_max,
                   rp.alpha_max};
    if (r.dribbling) {  // carrying the ball (it was in the running dribbler's zone)
      l.v_max = std::min(l.v_max, rp.dribbling_v_max);
      l.omega_max = std::min(l.omega_max, rp.dribbling_omega_max);
      l.alpha_max = std::min(l.alpha_max, rp.dribbling_alpha_max);
    }
    if (r.cmd.max_speed) l.v_max = std::clamp(*r.cmd.max_speed, 0.01, l.v_max);
    if (r.cmd.max_omega) l.omega_max = std::clamp(*r.cmd.max_omega, 0.01, l.omega_max);
    return l;
  }

  void step_once() {
    const double dt = params.physics_dt;
    const double now = time();
    const Eigen::Vector2d ball_pos = from_b2(ball->GetPosition());
    Eigen::Vector2d ball_vel = scaled_down(ball->GetLinearVelocity());

    // Robots: motion control, then the ball forces of their dribblers and kickers.
    bool held = false, kicked = false;
    Eigen::Vector2d dribble_accel = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      SimRobot& r = robots[i];
      rules.set_dribbler(i, r.cmd.dribbler);
      RobotKinematics k = kinematics(r);
      const MotionLimits limits = limits_for(r);
      VelocityCommand v = next_velocity(k.pos, k.vel, k.heading, k.omega, r.cmd.target_pos,
                                        r.cmd.target_heading, limits, dt);
      if (r.cmd.velocity) v.vel = track_velocity(k.vel, *r.cmd.velocity, limits, dt);
      if (r.cmd.angular_velocity) {
        v.omega = track_omega(k.omega, *r.cmd.angular_velocity, limits, dt);
      }
      k.accel = (v.vel - k.vel) / dt;
      k.alpha = (v.omega - k.omega) / dt;
      k.vel = v.vel;
      k.omega = v.omega;
      r.body->SetLinearVelocity(to_b2(v.vel));
      r.body->SetAngularVelocity(static_cast<float>(v.omega));

      const bool was = r.dribbling;
      r.dribbling = r.cmd.dribbler && in_dribbler_zone(k, ball_pos, params);
      if (r.dribbling != was) {
        events.push_back({now, was ? BallEventKind::kDribbleEnd : BallEventKind::kDribbleStart,
                          r.ref, ball_vel.norm()});
      }
      if (r.cmd.kick_speed && !kicked && now - r.last_kick >= params.kicker.recharge &&
          on_kicker(k, ball_pos, params)) {
        ball_vel = kick_velocity(k, *r.cmd.kick_speed, params.kicker);
        r.last_kick = now;
        kicked = true;
        events.push_back({now, BallEventKind::kKick, r.ref, ball_vel.norm()});
      } else if (r.dribbling) {
        dribble_accel += dribbler_force(k, ball_pos, ball_vel, params, r.face_pressed).accel;
        held = true;
      }
    }

    // Ball: a kick sets the velocity, a dribbler accelerates it, otherwise the carpet
    // decelerates it (half before the step, half after: exact for constant deceleration).
    const bool free = !kicked && !held;
    if (kicked) {
      phase.restart(ball_vel.norm(), params.ball);
    } else if (held) {
      ball_vel += dribble_accel * dt;
      phase.restart(ball_vel.norm(), params.ball);  // released with backspin: slides first
    } else {
      ball_vel = slowed(ball_vel, dt / 2);
    }
    ball->SetLinearVelocity(to_b2(ball_vel));

    world.Step(static_cast<float>(dt), params.velocity_iterations, params.position_iterations);
    ++steps;
    const std::vector<double> impulses = rules.take_face_impulses();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      robots[i].face_pressed = i < impulses.size() ? impulses[i] / (dt * params.ball.mass) : 0.0;
    }

    Eigen::Vector2d after = scaled_down(ball->GetLinearVelocity());
    if ((after - ball_vel).norm() > params.ball.impulse_threshold) {
      phase.restart(after.norm(), params.ball);  // bounced off a robot or a wall
    }
    if (free) {
      after = slowed(after, dt / 2);
      ball->SetLinearVelocity(to_b2(after));
    }
    record_touches(now);
  }

  Eigen::Vector2d slowed(const Eigen::Vector2d& v, double dt) {
    const double s = v.norm();
    if (s <= 0) return v;
    return v * (decelerate(s, dt, phase, params.ball) / s);
  }

  void record_touches(double now) {
    std::vector<std::size_t> t = rules.take_touches();
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    const double speed = scaled_down(ball->GetLinearVelocity()).norm();
    for (std::size_t i : t) events.push_back({now, BallEventKind::kTouch, robots[i].ref, speed});
  }

  world::RobotState robot_state(const SimRobot& r) const {
    world::RobotState s;
    s.team = r.ref.team;
    s.id = r.ref.id;
    s.pos = from_b2(r.body->GetPosition());
    s.heading = wrap_angle(r.body->GetAngle());
    s.vel = scaled_down(r.body->GetLinearVelocity());
    s.omega = r.body->GetAngularVelocity();
    return s;
  }
};

SimWorld::SimWorld(const SimParams& params, const world::FieldGeometry& field)
    : impl_(std::make_unique<Impl>(params, field)) {}
SimWorld::~SimWorld() = default;
SimWorld::SimWorld(SimWorld&&) noexcept = default;
SimWorld& SimWorld::operator=(SimWorld&&) noexcept = default;

void SimWorld::add_robot(RobotId robot, const Eigen::Vector2d& pos, double heading) {
  SimRobot r;
  r.ref = robot;
  r.body =
      detail::create_robot(impl_->world, impl_->robots.size(), pos, heading, impl_->params.robot);
  r.cmd.target_pos = pos;
  r.cmd.target_heading = heading;
  impl_->robots.push_back(std::move(r));
}

void SimWorld::place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel) {
  impl_->ball->SetTransform(to_b2(pos), 0.0f);
  impl_->ball->SetLinearVelocity(to_b2(vel));
  impl_->phase.restart(vel.norm(), impl_->params.ball);
}

void SimWorld::set_robot_velocity(RobotId robot, const Eigen::Vector2d& vel, double omega) {
  for (SimRobot& r : impl_->robots) {
    if (!(r.ref == robot)) continue;
    r.body->SetLinearVelocity(to_b2(vel));
    r.body->SetAngularVelocity(static_cast<float>(omega));
  }
}

void SimWorld::set_robot_limits(RobotId robot, std::optional<double> v_max,
                                std::optional<double> a_max) {
  for (SimRobot& r : impl_->robots) {
    if (r.ref != robot) continue;
    r.v_max = v_max;
    r.a_max = a_max;
  }
}

void SimWorld::set_command(RobotId robot, const RobotCommand& cmd) {
  for (SimRobot& r : impl_->robots) {
    if (r.ref == robot) r.cmd = cmd;
  }
}

void SimWorld::set_referee(const world::RefereeState& referee) { impl_->referee = referee; }
void SimWorld::set_start_time(Timestamp t0) { impl_->t0 = t0; }

void SimWorld::step() { impl_->step_once(); }

void SimWorld::step(Duration dt) {
  const auto n = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::floor(dt.to_seconds() / impl_->params.physics_dt + 1e-9)));
  for (std::int64_t i = 0; i < n; ++i) impl_->step_once();
}

double SimWorld::time() const { return impl_->time(); }
std::uint64_t SimWorld::steps() const { return impl_->steps; }
const SimParams& SimWorld::params() const { return impl_->params; }
const world::FieldGeometry& SimWorld::field() const { return impl_->field; }

world::BallState SimWorld::ball() const {
  world::BallState b;
  b.pos = from_b2(impl_->ball->GetPosition());
  b.vel = scaled_down(impl_->ball->GetLinearVelocity());
  return b;
}

std::optional<world::RobotState> SimWorld::robot(RobotId robot) const {
  for (const SimRobot& r : impl_->robots) {
    if (r.ref == robot) return impl_->robot_state(r);
  }
  return std::nullopt;
}

world::WorldFrame SimWorld::frame() const {
  world::WorldFrame f;
  f.index = impl_->steps;
  f.t_capture = impl_->time();
  f.time = impl_->t0 + Duration::seconds(impl_->time());
  f.ball = ball();
  for (const SimRobot& r : impl_->robots) f.robots.push_back(impl_->robot_state(r));
  std::sort(f.robots.begin(), f.robots.end(), [](const auto& a, const auto& b) {
    return RobotId{a.team, a.id} < RobotId{b.team, b.id};
  });
  f.referee = impl_->referee;
  f.field = impl_->field;
  return f;
}

std::vector<RobotId> SimWorld::ball_on_dribbler() const {
  std::vector<RobotId> out;
  for (const SimRobot& r : impl_->robots) {
    if (r.dribbling) out.push_back(r.ref);
  }
  return out;
}

std::vector<BallEvent> SimWorld::take_events() {
  std::vector<BallEvent> out;
  out.swap(impl_->events);
  return out;
}

}  // namespace skillscope::sim
