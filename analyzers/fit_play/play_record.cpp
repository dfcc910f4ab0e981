#include "analyzers/fit_play/play_record.h"

#include <algorithm>

namespace skillscope::analyzers::fit_play {

void PlayRecord::on_frame(const world::WorldFrame& f) {
  if (!origin_) origin_ = f.time;
  if (f.field.length > 0) field_length_ = f.field.length;
  RecordedFrame r;
  r.t = seconds(f.time);
  r.segment = f.segment;
  r.running = f.referee.running;
  r.command = f.referee.command;
  r.command_t = f.referee.known ? seconds(f.referee.command_time) : r.t;
  if (f.ball) {
    r.has_ball = true;
    r.bx = static_cast<float>(f.ball->pos.x());
    r.by = static_cast<float>(f.ball->pos.y());
  }
  r.yellow_keeper = f.referee.yellow.goalkeeper;
  r.blue_keeper = f.referee.blue.goalkeeper;
  r.blue_on_positive_half = f.referee.blue_on_positive_half;
  r.first_robot = static_cast<std::uint32_t>(robots_.size());
  for (const auto& b : f.robots) {
    robots_.push_back({b.team, b.id, static_cast<float>(b.pos.x()), static_cast<float>(b.pos.y()),
                       static_cast<float>(b.vel.x()), static_cast<float>(b.vel.y())});
  }
  r.robot_count = static_cast<std::uint32_t>(f.robots.size());
  frames_.push_back(r);
}

double PlayRecord::seconds(Timestamp t) const {
  if (!origin_) return 0;
  return static_cast<double>(t.ns() - origin_->ns()) * 1e-9;
}

std::size_t PlayRecord::index_at(double t) const {
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), t,
                                   [](const RecordedFrame& f, double v) { return f.t < v; });
  return static_cast<std::size_t>(it - frames_.begin());
}

}  // namespace skillscope::analyzers::fit_play
