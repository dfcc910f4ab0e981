#include "tests/support/synthetic_vision.h"

#include <cmath>

#include "core/common/angles.h"
#include "tests/support/messages.h"

namespace skillscope::testing {

double Rng::uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }

double Rng::gaussian() {
  // Box-Muller; 1 - u keeps the logarithm's argument in (0, 1].
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
}

double TwoPhaseKick::switch_time() const { return (1 - k_switch) * v0.norm() / acc_slide; }

BallTruth TwoPhaseKick::at(double t) const {
  BallTruth b;
  const double v = v0.norm();
  if (t <= t0 || v <= 0) {
    b.pos = p0;
    return b;
  }
  const Eigen::Vector2d dir = v0 / v;
  const double tau = t - t0;
  const double ts = switch_time();
  const double vs = k_switch * v;
  double s = 0, speed = 0;
  if (tau < ts) {
    s = v * tau - 0.5 * acc_slide * tau * tau;
    speed = v - acc_slide * tau;
  } else {
    const double s_slide = v * ts - 0.5 * acc_slide * ts * ts;
    const double tr = std::min(tau - ts, vs / acc_roll);
    s = s_slide + vs * tr - 0.5 * acc_roll * tr * tr;
    speed = vs - acc_roll * tr;
  }
  b.pos = p0 + s * dir;
  b.vel = speed * dir;
  return b;
}

RobotTruth circle_robot(world::TeamColor team, std::uint32_t id, const Eigen::Vector2d& center,
                        double radius, double angular_speed, double phase, double heading_offset,
                        double t) {
  RobotTruth r;
  r.team = team;
  r.id = id;
  const double a = phase + angular_speed * t;
  r.pos = center + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
  r.vel = radius * angular_speed * Eigen::Vector2d(-std::sin(a), std::cos(a));
  const double h = a + (angular_speed >= 0 ? kPi / 2 : -kPi / 2) + heading_offset;
  r.heading = std::remainder(h, 2 * kPi);
  r.omega = angular_speed;
  return r;
}

namespace {

// Camera k covers one quadrant (k = 0: x < 0, y < 0; 1: x >= 0, y < 0; 2: x < 0, y >= 0;
// 3: x >= 0, y >= 0) widened by half the overlap on the inner sides.
bool covers(int k, const Eigen::Vector2d& p, double half_overlap) {
  const bool right = (k & 1) != 0, top = (k & 2) != 0;
  const bool in_x = right ? p.x() >= -half_overlap : p.x() <= half_overlap;
  const bool in_y = top ? p.y() >= -half_overlap : p.y() <= half_overlap;
  return in_x && in_y;
}

}  // namespace

void generate_vision(const SyntheticScene& scene, const VisionSimOptions& o,
                     const std::function<void(std::int64_t, const SSL_WrapperPacket&)>& sink) {
  Rng rng(o.seed);
  const auto receive_ns = [&](double t_capture) {
    const double rel = (t_capture - o.t_start) * o.receive_clock_ratio + 0.004;
    return o.receive_t0_ns + static_cast<std::int64_t>(std::llround(rel * 1e9));
  };
  if (o.geometry_first) {
    sink(receive_ns(o.t_start) - 1'000'000,
         make_geometry(static_cast<int>(o.field_length * 1000),
                       static_cast<int>(o.field_width * 1000), o.field_length > 10 ? 1800 : 1000));
  }
  const auto steps = static_cast<std::int64_t>(std::floor(o.duration * o.rate_hz));
  std::uint32_t frame_number[4] = {0, 0, 0, 0};
  const double half = o.overlap / 2;
  std::vector<RobotTruth> robots(scene.robots.size());
  SSL_WrapperPacket packet;
  for (std::int64_t n = 0; n < steps; ++n) {
    for (int k = 0; k < 4; ++k) {
      const double t = o.t_start + static_cast<double>(n) / o.rate_hz + k * o.camera_phase_s;
      SSL_DetectionFrame& f = *packet.mutable_detection();
      f.Clear();
      f.set_frame_number(o.shared_frame_number ? static_cast<std::uint32_t>(n) : frame_number[k]++);
      f.set_t_capture(t);
      f.set_t_sent(t + 0.003);
      f.set_camera_id(static_cast<std::uint32_t>(k));
      const double ba = kPi / 4 + k * kPi / 2;
      const Eigen::Vector2d bias = o.camera_bias * Eigen::Vector2d(std::cos(ba), std::sin(ba));
      auto add_ball = [&](const Eigen::Vector2d& p) {
        auto* b = f.add_balls();
        b->set_confidence(0.9f);
        b->set_area(80);
        b->set_x(static_cast<float>((p.x() + bias.x() + o.noise_sigma * rng.gaussian()) * 1000));
        b->set_y(static_cast<float>((p.y() + bias.y() + o.noise_sigma * rng.gaussian()) * 1000));
        b->set_z(0);
        b->set_pixel_x(0);  // the true position is never written anywhere
        b->set_pixel_y(0);
      };
      if (scene.ball) {
        const auto ball = scene.ball(t);
        const bool dropped = rng.uniform() < o.ball_drop_probability;
        if (ball && ball->visible && !dropped && covers(k, ball->pos, half)) add_ball(ball->pos);
      }
      for (const auto& p : scene.static_false_balls) {
        if (t >= scene.static_false_from && covers(k, p, half)) add_ball(p);
      }
      if (rng.uniform() < o.false_ball_probability) {
        const Eigen::Vector2d p((rng.uniform() - 0.5) * o.field_length,
                                (rng.uniform() - 0.5) * o.field_width);
        if (covers(k, p, half)) add_ball(p);
      }
      for (std::size_t i = 0; i < scene.robots.size(); ++i) robots[i] = scene.robots[i](t);
      for (const auto& r : robots) {
        if (!r.visible || !covers(k, r.pos, half)) continue;
        auto* d = r.team == world::TeamColor::kYellow ? f.add_robots_yellow() : f.add_robots_blue();
        d->set_confidence(0.95f);
        d->set_robot_id(r.id);
        d->set_x(
            static_cast<float>((r.pos.x() + bias.x() + o.noise_sigma * rng.gaussian()) * 1000));
        d->set_y(
            static_cast<float>((r.pos.y() + bias.y() + o.noise_sigma * rng.gaussian()) * 1000));
        d->set_orientation(static_cast<float>(
            std::remainder(r.heading + o.heading_sigma * rng.gaussian(), 2 * kPi)));
        d->set_pixel_x(0);
        d->set_pixel_y(0);
        d->set_height(150);
      }
      sink(receive_ns(t), packet);
    }
  }
}

SyntheticScene match_like_scene() {
  SyntheticScene s;
  for (std::uint32_t id = 0; id < 6; ++id) {
    for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
      const double side = team == world::TeamColor::kYellow ? 1.0 : -1.0;
      const Eigen::Vector2d c(side * (0.8 + 0.6 * id), -2.0 + 0.8 * id);
      const double w = (0.6 + 0.15 * id) * (id % 2 == 0 ? 1 : -1);
      s.robots.push_back(
          [=](double t) { return circle_robot(team, id, c, 0.5 + 0.1 * id, w, id, 0.0, t); });
    }
  }
  s.ball = [](double t) -> std::optional<BallTruth> {
    // A new kick every 4 s from a point on a circle, toward the middle of the field.
    const double period = 4.0;
    const double k = std::floor(t / period);
    const double a = 1.3 * k;
    TwoPhaseKick kick;
    kick.t0 = k * period;
    kick.p0 = Eigen::Vector2d(2.5 * std::cos(a), 1.5 * std::sin(a));
    kick.v0 = -kick.p0.normalized() * (2.0 + std::fmod(k, 3.0));
    return kick.at(t);
  };
  return s;
}

}  // namespace skillscope::testing
