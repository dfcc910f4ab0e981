#include "core/world/ball_tracker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace skillscope::world {
namespace {
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a) { return Eigen::Rotation2Dd(a) * v; }
}  // namespace

void BallTracker::clear() {
  tracks_.clear();
  chosen_.reset();
}

void BallTracker::prune(double t) {
  std::erase_if(tracks_, [&](const Track& tr) {
    const double unseen = t - tr.last_update;
    if (!tr.confirmed(cfg_)) return unseen > cfg_.ball_candidate_timeout_s;
    return unseen > (tr.hidden ? cfg_.ball_occluded_timeout_s : cfg_.ball_lost_timeout_s);
  });
}

bool BallTracker::predict(Track& track, double t) const {
  const double dt = t - track.kf.time();
  if (!(dt > 0)) return true;
  const Eigen::Vector2d v0 = track.kf.vel();
  track.kf.predict(t, cfg_.ball_jerk_sigma, cfg_.ball_accel_tau_s);
  // Friction stops a ball; it never drives it backwards.
  const Eigen::Vector2d v1 = track.kf.vel();
  if (v0.dot(v1) < 0 || (v0.isZero() && !v1.isZero())) {
    track.kf.set_velocity(Eigen::Vector2d::Zero());
    track.kf.set_acceleration(Eigen::Vector2d::Zero());
    return false;
  }
  return true;
}

void BallTracker::record(Track& track, double t, const PlanarAccelFilter& predicted,
                         bool linked) const {
  if (cfg_.ball_smoothing_lag_s > 0)
    track.smoother.record(t, predicted, track.kf, linked, cfg_.ball_accel_tau_s);
}

bool BallTracker::smooth(int track, double t, BallState& ball) const {
  if (cfg_.ball_smoothing_lag_s <= 0) return false;
  for (const auto& tr : tracks_) {
    if (tr.id == track) return tr.smoother.smoothed(t, cfg_.ball_accel_tau_s, ball.pos, ball.vel);
  }
  return false;
}

void BallTracker::forget_before(double t) {
  for (auto& tr : tracks_) tr.smoother.forget_before(t);
}

void BallTracker::update(const CameraFrame& frame) {
  if (frame.balls.empty()) return;  // most cameras see no ball at a given moment
  const double t = frame.t_capture;
  pairs_.clear();
  predicted_.resize(tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Track& tr = tracks_[i];
    // Only the mean is needed to gate; the covariance is predicted for tracks that update.
    predicted_[i] = tr.kf.predicted_pos(t);
    const double reach = cfg_.ball_gate_margin_m + cfg_.ball_max_speed * (t - tr.last_update);
    for (std::size_t j = 0; j < frame.balls.size(); ++j) {
      // Squared distances reject most pairs without a square root.
      const double d2 = (frame.balls[j].pos - predicted_[i]).squaredNorm();
      if (d2 > 4 * reach * reach) continue;
      const double d = std::sqrt(d2);
      if (d <= reach) pairs_.push_back({d, i, j});
    }
  }
  // Confirmed tracks first, then nearest; indices break ties (determinism).
  std::sort(pairs_.begin(), pairs_.end(), [&](const Pair& a, const Pair& b) {
    const bool ca = tracks_[a.track].confirmed(cfg_), cb = tracks_[b.track].confirmed(cfg_);
    if (ca != cb) return ca;
    if (a.dist != b.dist) return a.dist < b.dist;
    return std::pair{a.track, a.det} < std::pair{b.track, b.det};
  });
  det_used_.assign(frame.balls.size(), 0);
  track_used_.assign(tracks_.size(), 0);
  for (const Pair& p : pairs_) {
    if (det_used_[p.det] || track_used_[p.track]) continue;
    det_used_[p.det] = track_used_[p.track] = 1;
    Track& tr = tracks_[p.track];
    const BallDetection& d = frame.balls[p.det];
    bool linked = predict(tr, t);
    if (tr.kf.nis(d.pos, cfg_.ball_meas_sigma_m) > cfg_.ball_maneuver_nis) {
      // Kicked, bounced or released since the previous detection.
      tr.kf.inflate_velocity(cfg_.ball_maneuver_vel_sigma, t - tr.last_update,
                             cfg_.ball_accel_sigma);
      linked = false;
    }
    const PlanarAccelFilter predicted = tr.kf;
    tr.kf.update(d.pos, cfg_.ball_meas_sigma_m);
    record(tr, t, predicted, linked);
    tr.last_update = t;
    ++tr.updates;
    if (!tr.moved && (tr.kf.pos() - tr.birth_pos).norm() > cfg_.ball_moved_distance_m)
      tr.moved = true;
    tr.z = d.z.value_or(0.0);
    tr.hidden.reset();
    predicted_[p.track] = tr.kf.pos();  // predicted_pos(t) of an updated track
  }
  for (std::size_t j = 0; j < frame.balls.size(); ++j) {
    if (det_used_[j]) continue;
    const BallDetection& d = frame.balls[j];
    // Against every track, including candidates opened by earlier detections of this
    // packet (their predicted position is their birth place).
    const double min_d = cfg_.ball_new_track_min_distance_m;
    bool near_track = false;
    for (std::size_t i = 0; i < tracks_.size() && !near_track; ++i) {
      const Eigen::Vector2d p =
          i < predicted_.size() ? predicted_[i] : tracks_[i].kf.predicted_pos(t);
      const double d2 = (p - d.pos).squaredNorm();
      near_track = d2 < 4 * min_d * min_d && std::sqrt(d2) < min_d;
    }
    if (near_track || static_cast<int>(tracks_.size()) >= cfg_.ball_max_tracks) continue;
    Track& tr = tracks_.emplace_back();  // filled in place, not copied in
    tr.id = next_id_++;
    tr.kf.reset(t, d.pos, cfg_.ball_meas_sigma_m, cfg_.ball_maneuver_vel_sigma,
                cfg_.ball_accel_sigma);
    tr.born = t;
    tr.birth_pos = d.pos;
    tr.last_update = t;
    tr.updates = 1;
    tr.z = d.z.value_or(0.0);
    record(tr, t, tr.kf, false);
  }
}

const BallTracker::Track* BallTracker::choose(double t, double cycle_start) {
  const Track* current = nullptr;
  for (const auto& tr : tracks_) {
    if (chosen_ && tr.id == *chosen_) current = &tr;
  }
  // Among candidates: moved beats still, then the most recent detection, then the most
  // detections; creation order breaks ties.
  const auto rank = [](const Track& tr) {
    return std::tuple{tr.moved, tr.last_update, tr.updates};
  };
  const Track* pick = nullptr;
  if (current != nullptr) {
    // Keep the chosen ball while it lives. A confirmed track seen now replaces it when the
    // chosen one has been unseen (and not hidden under a robot) for ball_switch_after_s;
    // at once when the track was born after the chosen one vanished (the ball was moved
    // beyond the gate: placement, teleport, a kick while hidden), while older candidates
    // are likely false; and when the chosen one is still but the other rolls away (a
    // reflection against the ball).
    const bool missing = current->last_update < cycle_start;
    const bool stale = !current->hidden && t - current->last_update > cfg_.ball_switch_after_s;
    for (const auto& tr : tracks_) {
      if (&tr == current || !tr.confirmed(cfg_) || tr.last_update < cycle_start) continue;
      const bool reborn = missing && tr.born > current->last_update;
      const bool outmoved = !current->moved && tr.moved;
      if ((stale || reborn || outmoved) && (pick == nullptr || rank(tr) > rank(*pick))) pick = &tr;
    }
    if (pick == nullptr) return current;
  } else {
    for (const auto& tr : tracks_) {
      if (tr.confirmed(cfg_) && (pick == nullptr || rank(tr) > rank(*pick))) pick = &tr;
    }
  }
  if (pick != nullptr) chosen_ = pick->id;
  return pick;
}

std::optional<BallState> BallTracker::step(double t, double cycle_start,
                                           const std::vector<RobotState>& robots) {
  const double cover = cfg_.robot_radius_m + cfg_.ball_radius_m + cfg_.ball_occlusion_margin_m;
  for (auto& tr : tracks_) {
    if (!tr.confirmed(cfg_) || tr.last_update >= cycle_start) continue;
    const bool linked = predict(tr, t);
    if (tr.hidden) {
      const auto it = std::find_if(robots.begin(), robots.end(), [&](const RobotState& r) {
        return r.team == tr.hidden->team && r.id == tr.hidden->id;
      });
      if (it == robots.end()) {
        tr.hidden.reset();  // the robot is gone too: let the ball coast
      } else {
        tr.kf.set_position(it->pos + rotate(tr.hidden->offset, it->heading));
        tr.kf.set_velocity(it->vel);
        tr.kf.set_acceleration(Eigen::Vector2d::Zero());
      }
      record(tr, t, tr.kf, false);
      continue;
    }
    // Not seen this step: is a robot standing on it? Take the nearest that covers it.
    const RobotState* under = nullptr;
    double best = cover;
    for (const auto& r : robots) {
      const double d = (r.pos - tr.kf.pos()).norm();
      if (d <= best) {
        best = d;
        under = &r;
      }
    }
    if (under != nullptr) {
      tr.hidden =
          Occlusion{under->team, under->id, rotate(tr.kf.pos() - under->pos, -under->heading)};
      tr.kf.set_velocity(under->vel);
    }
    record(tr, t, tr.kf, under == nullptr && linked);
  }
  prune(t);
  // A bound on the history for callers that never call forget_before (no frame older
  // than the lag is smoothed again once a second has passed).
  if (cfg_.ball_smoothing_lag_s > 0) forget_before(t - cfg_.ball_smoothing_lag_s - 1.0);
  const Track* ball = choose(t, cycle_start);
  if (ball == nullptr) {
    chosen_.reset();
    return std::nullopt;
  }
  Track copy = *ball;
  predict(copy, t);
  BallState s;
  s.pos = copy.kf.pos();
  s.vel = copy.kf.vel();
  s.z = ball->z;
  s.seen = ball->last_update >= cycle_start;
  s.age = Duration::seconds(std::max(0.0, t - ball->last_update));
  return s;
}

}  // namespace skillscope::world
