#include "analyzers/kick_detector.h"

#include <cmath>
#include <utility>

namespace skillscope::analyzers {
void KickDetector::update(const world::WorldFrame& f) {
  Sample s;
  s.time = f.time;
  s.t_capture = f.t_capture;
  s.running = f.referee.running;
  if (f.ball) {
    s.has_ball = true;
    s.ball = f.ball->pos;
    s.ball_z = f.ball->z;
    s.ball_speed = f.ball->vel.norm();
    double best = 1e9;
    s.robots.reserve(f.robots.size());
    for (const auto& r : f.robots) {
      s.robots.emplace_back(RobotRef{r.team, r.id}, r.pos);
      const double d = (r.pos - s.ball).norm();
      if (d < best) {
        best = d;
        s.robot = RobotRef{r.team, r.id};
        s.robot_pos = r.pos;
        s.robot_heading = r.heading;
        s.robot_heading_known = r.heading_known;
      }
    }
    s.robot_distance = best;
  }
  // Time went back (a new log segment, a clock set back): the buffered samples belong to
  // another timeline. Evaluate them as at the end of a log and start afresh, so that the
  // windows below, which prune by time, keep bounding the buffers.
  if (!buf_.empty() && s.time < buf_.back().time) {
    flush();
    past_.clear();
    last_kick_.reset();
  }
  buf_.push_back(s);
  while (buf_.size() > 1 &&
         buf_.back().time - buf_.front().time > Duration::seconds(cfg_.speed_window)) {
    evaluate_front();
    pop_front();
  }
}

void KickDetector::pop_front() {
  past_.push_back(std::move(buf_.front()));
  buf_.pop_front();
  const Timestamp now = buf_.empty() ? past_.back().time : buf_.front().time;
  while (!past_.empty() && (now - past_.front().time > Duration::seconds(cfg_.arrival_window) ||
                            past_.front().time > now)) {
    past_.pop_front();
  }
}

std::optional<Eigen::Vector2d> KickDetector::arrival_velocity(const Sample& k) const {
  // Between the oldest sample in the window and the newest one at least 30 ms before the
  // contact frame, so that the contact (which may already have turned the ball) stays out
  // of it; a baseline of 30 ms or more keeps 3 mm of vision noise under 0.15 m/s.
  constexpr double kClear = 0.03;  // s
  const Sample* first = nullptr;
  const Sample* last = nullptr;
  for (const Sample& s : past_) {
    const double dt = (k.time - s.time).to_seconds();
    if (dt > cfg_.arrival_window || !s.has_ball) continue;
    if (dt < kClear) break;
    if (!first) first = &s;
    last = &s;
  }
  if (!first || (last->time - first->time).to_seconds() < kClear) return std::nullopt;
  return (last->ball - first->ball) / (last->time - first->time).to_seconds();
}

void KickDetector::flush() {
  while (!buf_.empty()) {
    evaluate_front();
    pop_front();
  }
}

void KickDetector::evaluate_front() {
  const Sample& k = buf_.front();
  if (!k.has_ball || !k.robot || k.robot_distance > cfg_.start_radius) return;
  if (last_kick_ && k.time - *last_kick_ < Duration::seconds(cfg_.min_separation)) return;
  const Eigen::Vector2d heading(std::cos(k.robot_heading), std::sin(k.robot_heading));
  const Eigen::Vector2d normal(-heading.y(), heading.x());
  double prev = k.robot_distance;
  const Sample* end = nullptr;
  const Sample* contact = &k;  // the last sample before the ball leaves the robot
  bool chip = false;
  for (std::size_t i = 1; i < buf_.size(); ++i) {
    const Sample& s = buf_[i];
    if (s.time - k.time > Duration::seconds(cfg_.window)) break;
    if (!s.has_ball) continue;
    // Distance to where the kicker is now: a ball dribbled along does not recede.
    Eigen::Vector2d kicker_now = k.robot_pos;
    for (const auto& [ref, pos] : s.robots)
      if (ref == *k.robot) kicker_now = pos;
    const double d = (s.ball - kicker_now).norm();
    if (d < prev - cfg_.recede_tolerance) return;  // the ball must recede every frame
    if (d <= k.robot_distance + cfg_.recede_tolerance && contact == &buf_[i - 1]) contact = &s;
    prev = std::max(prev, d);
    chip = chip || s.ball_z > cfg_.chip_height;
    end = &s;
  }
  if (!end) return;
  if (prev < cfg_.end_radius) return;
  // The ball must leave ahead of the kicker's face; a robot whose orientation the log does
  // not give is judged by the ball leaving its reach fast alone.
  if (k.robot_heading_known) {
    const Eigen::Vector2d rel = end->ball - k.robot_pos;
    const double ahead = rel.dot(heading), side = std::abs(rel.dot(normal));
    if (ahead < cfg_.min_ahead) return;
    if (side > cfg_.lateral + cfg_.lateral_per_m * ahead) return;
  }
  const double dt = (end->time - k.time).to_seconds();
  if (dt <= 0 || (end->ball - k.ball).norm() / dt < cfg_.min_speed) return;
  // A ball that leaves the robot slower than it came bounced off it.
  // (Ground speeds: a kicker's speed is not always added to its own motion, so a one-touch
  // kick by a robot driving into the ball can leave slower relative to the robot.)
  if (const auto in = arrival_velocity(k)) {
    if ((end->ball - k.ball).norm() / dt < in->norm() + cfg_.rebound_margin) return;
  }

  KickEvent e;
  e.kicker = *k.robot;
  e.time = contact->time;
  e.t_capture = contact->t_capture;
  e.position = contact->ball;
  const Eigen::Vector2d travel = end->ball - k.ball;
  e.direction = std::atan2(travel.y(), travel.x());
  e.chip = chip;
  e.set_piece = !k.running;
  double vmax = (end->ball - k.ball).norm() / dt;
  for (const auto& s : buf_) vmax = std::max(vmax, s.ball_speed);
  e.speed = vmax;
  kicks_.push_back(e);
  last_kick_ = contact->time;
}

}  // namespace skillscope::analyzers
