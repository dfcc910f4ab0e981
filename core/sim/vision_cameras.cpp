#include "core/sim/vision_cameras.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace skillscope::sim {
namespace {
constexpr double kMm = 1000.0;
bool inside(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
}
float confidence(Random& rng) { return static_cast<float>(0.85 + 0.14 * rng.uniform()); }
}  // namespace

CameraRig::CameraRig(const world::FieldGeometry& field, const CameraParams& p, std::uint64_t seed,
                     std::uint64_t episode)
    : field_(field), p_(p) {
  const double hx = field.length / 2 + field.boundary_width;
  const double hy = field.width / 2 + field.boundary_width;
  const double ov = p.overlap;
  // Cells along x: 2 (four cameras) or 4 (eight); always 2 along y.
  const int columns = p.count == 8 ? 4 : 2;
  const auto count = static_cast<std::uint32_t>(2 * columns);
  constexpr double kImageWidth = 780, kImageHeight = 580;  // px
  for (std::uint32_t i = 0; i < count; ++i) {
    Camera c;
    c.id = i;
    const int column = static_cast<int>(i % static_cast<std::uint32_t>(columns));
    const bool top = i >= static_cast<std::uint32_t>(columns);
    // Cell edges on the lines between cells, the outer ones on the boundary's edge.
    const double x0 = -field.length / 2 + column * field.length / columns;
    const double x1 = x0 + field.length / columns;
    c.min = {column == 0 ? -hx : x0 - ov, top ? -ov : -hy};
    c.max = {column == columns - 1 ? hx : x1 + ov, top ? hy : ov};
    c.centre = 0.5 * (c.min + c.max);
    const Eigen::Vector2d size = c.max - c.min;
    c.height = std::max(p.height,
                        p.focal_length * std::max(size.x() / kImageWidth, size.y() / kImageHeight));
    const std::uint32_t k = i % 4;
    c.period = 1.0 / p.rates[k];
    c.next = p.phases[k] + (i >= 4 ? 0.5 * c.period : 0.0);
    c.rng = Random::stream(seed, episode, Stream::kCamera, i);
    cameras_.push_back(std::move(c));
  }
}

SSL_DetectionFrame CameraRig::build(Camera& c, const world::WorldFrame& truth, double t,
                                    double epoch) {
  const double back = t - truth.t_capture;  // <= 0: extrapolate back to the capture time
  SSL_DetectionFrame f;
  f.set_frame_number(c.frame_number++);
  f.set_t_capture(epoch + t);
  f.set_t_sent(epoch + t + p_.latency);
  f.set_camera_id(c.id);
  auto pixel = [&](const Eigen::Vector2d& p, auto* det) {
    const Eigen::Vector2d px = p_.focal_length * (p - c.centre) / c.height;
    det->set_pixel_x(static_cast<float>(390 + px.x()));
    det->set_pixel_y(static_cast<float>(290 - px.y()));
  };
  if (truth.ball) {
    const Eigen::Vector2d pos = truth.ball->pos + truth.ball->vel * back;
    if (inside(pos, c.min, c.max) && !c.rng.chance(p_.miss_probability)) {
      const Eigen::Vector2d seen(pos.x() + c.rng.gaussian(p_.sigma_position),
                                 pos.y() + c.rng.gaussian(p_.sigma_position));
      auto* b = f.add_balls();
      b->set_confidence(confidence(c.rng));
      b->set_area(80);
      b->set_x(static_cast<float>(seen.x() * kMm));
      b->set_y(static_cast<float>(seen.y() * kMm));
      b->set_z(0.0f);
      pixel(seen, b);
    }
  }
  for (const world::RobotState& r : truth.robots) {
    const Eigen::Vector2d pos = r.pos + r.vel * back;
    if (!inside(pos, c.min, c.max) || c.rng.chance(p_.miss_probability)) continue;
    const Eigen::Vector2d seen(pos.x() + c.rng.gaussian(p_.sigma_position),
                               pos.y() + c.rng.gaussian(p_.sigma_position));
    double heading = r.heading + r.omega * back + c.rng.gaussian(p_.sigma_orientation);
    heading = wrap_angle(heading);
    auto* d = r.team == world::TeamColor::kYellow ? f.add_robots_yellow() : f.add_robots_blue();
    d->set_confidence(confidence(c.rng));
    d->set_robot_id(r.id);
    d->set_x(static_cast<float>(seen.x() * kMm));
    d->set_y(static_cast<float>(seen.y() * kMm));
    d->set_orientation(static_cast<float>(heading));
    d->set_height(150.0f);
    pixel(seen, d);
  }
  return f;
}

std::vector<CameraFrame> CameraRig::capture(const world::WorldFrame& truth, double epoch) {
  std::vector<CameraFrame> out;
  for (Camera& c : cameras_) {
    while (c.next <= truth.t_capture + 1e-12) {
      out.push_back({c.next, build(c, truth, c.next, epoch)});
      c.next += c.period;
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const CameraFrame& a, const CameraFrame& b) {
    return a.t_capture < b.t_capture;
  });
  return out;
}

SSL_GeometryData CameraRig::geometry(double acc_slide, double acc_roll, double k_switch) const {
  SSL_GeometryData g;
  auto* f = g.mutable_field();
  auto mm = [](double m) { return static_cast<std::int32_t>(std::lround(m * kMm)); };
  f->set_field_length(mm(field_.length));
  f->set_field_width(mm(field_.width));
  f->set_goal_width(mm(field_.goal_width));
  f->set_goal_depth(mm(field_.goal_depth));
  f->set_boundary_width(mm(field_.boundary_width));
  f->set_penalty_area_depth(mm(field_.penalty_area_depth));
  f->set_penalty_area_width(mm(field_.penalty_area_width));
  f->set_center_circle_radius(mm(field_.center_circle_radius));
  f->set_line_thickness(10);
  f->set_ball_radius(static_cast<float>(field_.ball_radius * kMm));
  f->set_max_robot_radius(static_cast<float>(field_.max_robot_radius * kMm));
  for (const Camera& c : cameras_) {
    auto* cal = g.add_calib();
    cal->set_camera_id(c.id);
    cal->set_focal_length(static_cast<float>(p_.focal_length));
    cal->set_principal_point_x(390);
    cal->set_principal_point_y(290);
    cal->set_distortion(0);
    cal->set_q0(1);  // looking straight down
    cal->set_q1(0);
    cal->set_q2(0);
    cal->set_q3(0);
    cal->set_tx(static_cast<float>(-c.centre.x() * kMm));
    cal->set_ty(static_cast<float>(c.centre.y() * kMm));
    cal->set_tz(static_cast<float>(c.height * kMm));
    cal->set_derived_camera_world_tx(static_cast<float>(c.centre.x() * kMm));
    cal->set_derived_camera_world_ty(static_cast<float>(c.centre.y() * kMm));
    cal->set_derived_camera_world_tz(static_cast<float>(c.height * kMm));
    cal->set_pixel_image_width(780);
    cal->set_pixel_image_height(580);
  }
  auto* model = g.mutable_models()->mutable_straight_two_phase();
  model->set_acc_slide(acc_slide);
  model->set_acc_roll(acc_roll);
  model->set_k_switch(k_switch);
  return g;
}

}  // namespace skillscope::sim
