#include "tests/support/messages.h"

namespace skillscope::testing {
namespace {
void fill_robot(SSL_DetectionRobot* r, const RobotDet& d) {
  r->set_confidence(d.confidence);
  r->set_robot_id(d.id);
  r->set_x(static_cast<float>(d.x_mm));
  r->set_y(static_cast<float>(d.y_mm));
  r->set_orientation(static_cast<float>(d.orientation));
  r->set_pixel_x(0);
  r->set_pixel_y(0);
}
}  // namespace

SSL_DetectionFrame make_detection_frame(std::uint32_t camera, std::uint32_t frame_number,
                                        double t_capture, const std::vector<BallDet>& balls,
                                        const std::vector<RobotDet>& yellow,
                                        const std::vector<RobotDet>& blue) {
  SSL_DetectionFrame f;
  f.set_frame_number(frame_number);
  f.set_t_capture(t_capture);
  f.set_t_sent(t_capture + 0.002);
  f.set_camera_id(camera);
  for (const auto& b : balls) {
    auto* d = f.add_balls();
    d->set_confidence(b.confidence);
    d->set_x(static_cast<float>(b.x_mm));
    d->set_y(static_cast<float>(b.y_mm));
    d->set_pixel_x(0);
    d->set_pixel_y(0);
  }
  for (const auto& r : yellow) fill_robot(f.add_robots_yellow(), r);
  for (const auto& r : blue) fill_robot(f.add_robots_blue(), r);
  return f;
}

SSL_WrapperPacket make_vision(const SSL_DetectionFrame& frame) {
  SSL_WrapperPacket w;
  *w.mutable_detection() = frame;
  return w;
}

SSL_WrapperPacket make_geometry(int length_mm, int width_mm, int goal_width_mm) {
  SSL_WrapperPacket w;
  auto* f = w.mutable_geometry()->mutable_field();
  f->set_field_length(length_mm);
  f->set_field_width(width_mm);
  f->set_goal_width(goal_width_mm);
  f->set_goal_depth(180);
  f->set_boundary_width(300);
  return w;
}

RoboCup2014Legacy::Wrapper::SSL_WrapperPacket make_legacy_vision(const SSL_DetectionFrame& frame) {
  RoboCup2014Legacy::Wrapper::SSL_WrapperPacket w;
  *w.mutable_detection() = frame;
  return w;
}

RoboCup2014Legacy::Wrapper::SSL_WrapperPacket make_legacy_geometry(int length_mm, int width_mm) {
  RoboCup2014Legacy::Wrapper::SSL_WrapperPacket w;
  auto* f = w.mutable_geometry()->mutable_field();
  f->set_line_width(10);
  f->set_field_length(length_mm);
  f->set_field_width(width_mm);
  f->set_boundary_width(250);
  f->set_referee_width(425);
  f->set_goal_width(1000);
  f->set_goal_depth(180);
  f->set_goal_wall_width(20);
  f->set_center_circle_radius(500);
  f->set_defense_radius(1000);
  f->set_defense_stretch(500);
  f->set_free_kick_from_defense_dist(200);
  f->set_penalty_spot_from_field_line_dist(1000);
  f->set_penalty_line_from_spot_dist(400);
  return w;
}

Referee make_referee(std::uint64_t packet_us, Referee::Stage stage, Referee::Command command,
                     std::uint32_t command_counter, const std::string& yellow,
                     const std::string& blue, std::uint32_t yellow_score,
                     std::uint32_t blue_score) {
  Referee r;
  r.set_packet_timestamp(packet_us);
  r.set_stage(stage);
  r.set_command(command);
  r.set_command_counter(command_counter);
  r.set_command_timestamp(packet_us);
  for (auto [info, name, score] : {std::tuple{r.mutable_yellow(), yellow, yellow_score},
                                   std::tuple{r.mutable_blue(), blue, blue_score}}) {
    info->set_name(name);
    info->set_score(score);
    info->set_red_cards(0);
    info->set_yellow_cards(0);
    info->set_timeouts(4);
    info->set_timeout_time(300000000);
    info->set_goalkeeper(0);
  }
  return r;
}

TrackerWrapperPacket make_tracker(const std::string& uuid, const std::string& source,
                                  std::uint32_t frame_number, double timestamp_s) {
  TrackerWrapperPacket t;
  t.set_uuid(uuid);
  t.set_source_name(source);
  auto* f = t.mutable_tracked_frame();
  f->set_frame_number(frame_number);
  f->set_timestamp(timestamp_s);
  return t;
}

}  // namespace skillscope::testing
