#include "core/world/robot_tracker.h"

#include <algorithm>

namespace skillscope::world {

void RobotTracker::start(Track& track, const RobotDetection& d, double t) const {
  track.pos.reset(t, d.pos, cfg_.robot_meas_sigma_m, cfg_.robot_initial_speed_sigma);
  track.has_heading = d.heading.has_value();
  if (d.heading)
    track.heading.reset(t, *d.heading, cfg_.robot_heading_sigma, cfg_.robot_initial_omega_sigma);
  track.last_update = t;
  track.updates = 1;
  track.outlier_pos.reset();
}

void RobotTracker::predict(Track& track, double t) const {
  // Coast on the velocity for max_extrapolation_s, then hold still: a robot that vanished
  // for long is more likely to have stopped than to fly on.
  const double limit = track.last_update + cfg_.max_extrapolation_s;
  if (t > limit) {
    track.pos.predict(limit, cfg_.robot_accel_sigma);
    track.pos.set_velocity(Eigen::Vector2d::Zero());
    if (track.has_heading) {
      track.heading.predict(limit, cfg_.robot_angular_accel_sigma);
      track.heading.set_omega(0);
    }
  }
  track.pos.predict(t, cfg_.robot_accel_sigma);
  if (track.has_heading) track.heading.predict(t, cfg_.robot_angular_accel_sigma);
}

void RobotTracker::apply(Track& track, const RobotDetection& d, double t) {
  track.pos.update(d.pos, cfg_.robot_meas_sigma_m);
  if (d.heading) {
    if (track.has_heading) {
      track.heading.update(*d.heading, cfg_.robot_heading_sigma);
    } else {
      track.heading.reset(t, *d.heading, cfg_.robot_heading_sigma, cfg_.robot_initial_omega_sigma);
      track.has_heading = true;
    }
  }
  track.last_update = t;
  ++track.updates;
  track.outlier_pos.reset();
}

RobotTracker::Track& RobotTracker::find_or_add(TeamColor team, std::uint32_t id, bool& added) {
  const auto t = static_cast<std::size_t>(team);
  if (id < kTableIds && t < 2) [[likely]] {
    const std::size_t slot = t * kTableIds + id;
    Track& track = table_[slot];
    added = (live_ >> slot & 1U) == 0;
    if (added) [[unlikely]] {
      track = Track{};
      live_ |= 1U << slot;
    }
    return track;
  }
  return find_or_add_other(team, id, added);
}

RobotTracker::Track& RobotTracker::find_or_add_other(TeamColor team, std::uint32_t id,
                                                     bool& added) {
  const auto [it, inserted] = others_.try_emplace(Key{static_cast<int>(team), id});
  added = inserted;
  return it->second;
}

void RobotTracker::associate(Track& track, const RobotDetection& best, double t) {
  const double best_d2 = (best.pos - track.pos.pos()).squaredNorm();  // no square root
  const double reach = cfg_.robot_gate_margin_m + cfg_.robot_max_speed * (t - track.last_update);
  if (best_d2 <= reach * reach) {
    apply(track, best, t);
    return;
  }
  // An outlier. Two consistent outliers after robot_reinit_after_s without an accepted
  // detection mean the robot really is elsewhere (placed, or the track was wrong).
  const bool consistent =
      track.outlier_pos &&
      (best.pos - *track.outlier_pos).norm() <=
          cfg_.robot_gate_margin_m + cfg_.robot_max_speed * (t - track.outlier_time);
  if (consistent && t - track.last_update >= cfg_.robot_reinit_after_s) {
    start(track, best, t);
  } else {
    track.outlier_pos = best.pos;
    track.outlier_time = t;
  }
}

void RobotTracker::update(const CameraFrame& frame) {
  // The usual packet: table ids only, each at most once. Tracks never interact, so each
  // detection goes straight to its track.
  std::uint32_t in_packet = 0;
  bool usual = true;
  for (const RobotDetection& d : frame.robots) {
    if (!d.has_id) continue;
    const auto team = static_cast<std::uint32_t>(d.team);
    if (d.id >= kTableIds || team >= 2) {
      usual = false;
      break;
    }
    const std::uint32_t bit = 1U << (team * kTableIds + d.id);
    usual = (in_packet & bit) == 0;
    if (!usual) break;
    in_packet |= bit;
  }
  if (!usual) {
    update_general(frame);
    return;
  }
  const double t = frame.t_capture;
  for (const RobotDetection& d : frame.robots) {
    if (!d.has_id) continue;
    bool added = false;
    Track& track = find_or_add(d.team, d.id, added);
    if (added) {
      start(track, d, t);
    } else {
      predict(track, t);
      associate(track, d, t);
    }
  }
}

void RobotTracker::update_general(const CameraFrame& frame) {
  const double t = frame.t_capture;
  const std::size_t n = frame.robots.size();
  // First pass: the track of every detection, and which tracks have several (a misread
  // pattern) in this packet. Tracks never interact, so the order in which they are then
  // updated is free; within one id the packet order decides ties (determinism).
  ++serial_;
  slots_.assign(n, nullptr);
  for (std::size_t k = 0; k < n; ++k) {
    const RobotDetection& d = frame.robots[k];
    if (!d.has_id) continue;
    bool added = false;
    Track& track = find_or_add(d.team, d.id, added);
    slots_[k] = &track;
    if (track.stamp == serial_) {
      track.several = true;
    } else {
      track.stamp = serial_;
      track.first = static_cast<std::uint32_t>(k);
      track.several = false;
      track.added = added;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    Track* track = slots_[k];
    if (track == nullptr || track->first != k) continue;
    if (track->added) {  // a new track starts at its first detection
      start(*track, frame.robots[k], t);
      continue;
    }
    predict(*track, t);
    const RobotDetection* best = &frame.robots[k];
    if (track->several) {
      // Of several detections with one id, take the nearest to the prediction.
      const Eigen::Vector2d predicted = track->pos.pos();
      double best_d2 = (best->pos - predicted).squaredNorm();
      for (std::size_t m = k + 1; m < n; ++m) {
        if (slots_[m] != track) continue;
        const double d2 = (frame.robots[m].pos - predicted).squaredNorm();
        if (d2 < best_d2) {
          best = &frame.robots[m];
          best_d2 = d2;
        }
      }
    }
    associate(*track, *best, t);
  }
}

void RobotTracker::clear() {
  live_ = 0;
  others_.clear();
}

void RobotTracker::prune(double t) {
  for (std::uint32_t bits = live_; bits != 0; bits &= bits - 1) {
    const int slot = std::countr_zero(bits);
    if (t - table_[slot].last_update > cfg_.robot_lost_timeout_s) live_ &= ~(1U << slot);
  }
  std::erase_if(others_, [&](const auto& kv) {
    return t - kv.second.last_update > cfg_.robot_lost_timeout_s;
  });
}

void RobotTracker::push_state(TeamColor team, std::uint32_t id, const Track& track, double t,
                              double cycle_start, std::vector<RobotState>& out) const {
  if (track.updates < cfg_.robot_confirm_updates) return;
  // The mean alone, predicted as predict() would: coast until the extrapolation limit,
  // then hold.
  const double coast_end = std::min(t, track.last_update + cfg_.max_extrapolation_s);
  const double coast = std::max(0.0, coast_end - track.pos.time());
  const bool holding = t > track.last_update + cfg_.max_extrapolation_s;
  RobotState s;
  s.team = team;
  s.id = id;
  s.pos = track.pos.pos() + coast * track.pos.vel();
  s.vel = holding ? Eigen::Vector2d::Zero() : track.pos.vel();
  s.heading_known = track.has_heading;
  if (track.has_heading) {
    const double turn = std::max(0.0, coast_end - track.heading.time());
    s.heading = wrap_angle(track.heading.angle() + turn * track.heading.omega());
    s.omega = holding ? 0.0 : track.heading.omega();
  }
  s.seen = track.last_update >= cycle_start;
  s.age = Duration::seconds(std::max(0.0, t - track.last_update));
  out.push_back(s);
}

void RobotTracker::states(double t, double cycle_start, std::vector<RobotState>& out) const {
  out.clear();
  auto other = others_.begin();
  for (int team = 0; team < 2; ++team) {
    const auto color = static_cast<TeamColor>(team);
    const std::uint32_t team_bits = live_ >> (team * kTableIds) & ((1U << kTableIds) - 1);
    for (std::uint32_t bits = team_bits; bits != 0; bits &= bits - 1) {
      const auto id = static_cast<std::uint32_t>(std::countr_zero(bits));
      push_state(color, id, table_[static_cast<std::size_t>(team) * kTableIds + id], t, cycle_start,
                 out);
    }
    // Map entries are sorted by (team, id), and their ids all come after the table's.
    for (; other != others_.end() && other->first.first == team; ++other) {
      push_state(color, other->first.second, other->second, t, cycle_start, out);
    }
  }
  for (; other != others_.end(); ++other) {  // a team value beyond blue (never translated)
    push_state(static_cast<TeamColor>(other->first.first), other->first.second, other->second, t,
               cycle_start, out);
  }
}

}  // namespace skillscope::world
