#include "core/world/robot_tracker.h"

#include <algorithm>

namespace skillscope::world {

void RobotTracker::start(Track& track, const RobotDetection& d, double t) const {
  track.pos.reset(t, d.pos, cfg_.robot_meas_sigma_m, cfg_.robot_initial_speed_sigma);
  track.has_heading = d.heading.has_value();
  if (d.heading) track.heading.reset(t, *d.heading, cfg_.robot_heading_sigma, cfg_.robot_initial_omega_sigma);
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

RobotTracker::Track& RobotTracker::find_or_add(const Key& key, bool& added) {
  auto it = std::lower_bound(tracks_.begin(), tracks_.end(), key,
                             [](const auto& entry, const Key& k) { return entry.first < k; });
  added = it == tracks_.end() || it->first != key;
  if (added) it = tracks_.insert(it, {key, Track{}});
  return it->second;
}

void RobotTracker::update(const CameraFrame& frame) {
  const double t = frame.t_capture;
  scratch_.clear();
  for (const auto& d : frame.robots) {
    if (d.has_id) scratch_.emplace_back(Key{static_cast<int>(d.team), d.id}, &d);
  }
  // Group by robot; a stable insertion sort (a packet holds a handful of robots) keeps
  // equal keys in packet order (determinism).
  for (std::size_t i = 1; i < scratch_.size(); ++i) {
    for (std::size_t j = i; j > 0 && scratch_[j].first < scratch_[j - 1].first; --j) {
      std::swap(scratch_[j], scratch_[j - 1]);
    }
  }
  for (std::size_t i = 0; i < scratch_.size();) {
    std::size_t j = i;
    while (j < scratch_.size() && scratch_[j].first == scratch_[i].first) ++j;
    bool inserted = false;
    Track& track = find_or_add(scratch_[i].first, inserted);
    if (inserted) {
      start(track, *scratch_[i].second, t);
      i = j;
      continue;
    }
    predict(track, t);
    // Of several detections with one id (a misread pattern), take the nearest.
    const RobotDetection* best = nullptr;
    double best_d2 = 0;  // squared distances: no square root per detection
    const Eigen::Vector2d predicted = track.pos.pos();
    for (std::size_t k = i; k < j; ++k) {
      const double d2 = (scratch_[k].second->pos - predicted).squaredNorm();
      if (best == nullptr || d2 < best_d2) {
        best = scratch_[k].second;
        best_d2 = d2;
      }
    }
    const double reach = cfg_.robot_gate_margin_m + cfg_.robot_max_speed * (t - track.last_update);
    if (best_d2 <= reach * reach) {
      apply(track, *best, t);
    } else {
      // An outlier. Two consistent outliers after robot_reinit_after_s without an accepted
      // detection mean the robot really is elsewhere (placed, or the track was wrong).
      const bool consistent =
          track.outlier_pos &&
          (best->pos - *track.outlier_pos).norm() <=
              cfg_.robot_gate_margin_m + cfg_.robot_max_speed * (t - track.outlier_time);
      if (consistent && t - track.last_update >= cfg_.robot_reinit_after_s) {
        start(track, *best, t);
      } else {
        track.outlier_pos = best->pos;
        track.outlier_time = t;
      }
    }
    i = j;
  }
}

void RobotTracker::prune(double t) {
  std::erase_if(tracks_, [&](const auto& kv) {
    return t - kv.second.last_update > cfg_.robot_lost_timeout_s;
  });
}

void RobotTracker::states(double t, double cycle_start, std::vector<RobotState>& out) const {
  out.clear();
  out.reserve(tracks_.size());
  for (const auto& [key, track] : tracks_) {
    if (track.updates < cfg_.robot_confirm_updates) continue;
    // The mean alone, predicted as predict() would: coast until the extrapolation limit,
    // then hold.
    const double coast_end = std::min(t, track.last_update + cfg_.max_extrapolation_s);
    const double coast = std::max(0.0, coast_end - track.pos.time());
    const bool holding = t > track.last_update + cfg_.max_extrapolation_s;
    RobotState s;
    s.team = static_cast<TeamColor>(key.first);
    s.id = key.second;
    s.pos = track.pos.pos() + coast * track.pos.vel();
    s.vel = holding ? Eigen::Vector2d::Zero() : track.pos.vel();
    if (track.has_heading) {
      const double turn = std::max(0.0, coast_end - track.heading.time());
      s.heading = wrap_angle(track.heading.angle() + turn * track.heading.omega());
      s.omega = holding ? 0.0 : track.heading.omega();
    }
    s.seen = track.last_update >= cycle_start;
    s.age = Duration::seconds(std::max(0.0, t - track.last_update));
    out.push_back(s);
  }
}

}  // namespace skillscope::world
