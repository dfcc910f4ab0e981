#include "analyzers/episode_tracker.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace skillscope::analyzers {

bool ball_on_dribbler(const world::RobotState& r, const Eigen::Vector2d& ball,
                      const ObservedSkillConfig& c) {
  const Eigen::Vector2d rel = ball - r.pos;
  if (rel.norm() > c.contact_distance) return false;
  if (!r.heading_known) return true;  // no orientation in the log: within reach is contact
  return std::abs(wrap_angle(std::atan2(rel.y(), rel.x()) - r.heading)) <= c.contact_angle;
}

ObservedSkill EpisodeTracker::classify(const PossessionEpisode& e, const ObservedSkillConfig& c) {
  const double duration = (e.end - e.control_start).to_seconds();
  const bool kicked = e.end_reason == EpisodeEnd::kKicked;
  if (duration <= c.kick_at_once) return kicked ? ObservedSkill::kKick : ObservedSkill::kNone;
  // Dribbling: the ball on the dribbler most of the time, or for a turn as large as D_R's
  // quick rotation to pt (a robot that first drove to the ball for a while has a low
  // contact share, but turned with the ball on its dribbler all the same).
  if (e.contact_fraction >= c.contact_fraction || e.contact_turn >= c.rotate_turn) {
    if (e.ball_displacement >= c.move_distance) return ObservedSkill::kDribblingMove;
    return ObservedSkill::kDribblingRotate;
  }
  // Without the dribbler: a robot aligned by eq. (1) from (almost) the start, within d of
  // the ball and facing where it kicked, ran K: the SDA had no aligning left to do, and K
  // only drove it onto the ball (its kicker arms once the ball would leave on its aim).
  // A robot that first turned or drove into that pose aligned: A-not-D.
  if (kicked && e.set_after <= c.kick_at_once) return ObservedSkill::kKick;
  return ObservedSkill::kAlignNonDribbling;
}

double EpisodeTracker::set_after(const std::vector<SetPose>& poses, Timestamp control_start,
                                 const ObservedSkillConfig& c) {
  if (poses.empty()) return 0;
  const double heading = poses.back().heading;
  auto set = [&](const SetPose& p) {
    return p.ball_distance <= c.set_distance &&
           std::abs(wrap_angle(p.heading - heading)) <= c.set_angle;
  };
  std::size_t first = poses.size();
  while (first > 0 && set(poses[first - 1])) --first;
  const Timestamp since = first < poses.size() ? poses[first].t : poses.back().t;
  return std::max(0.0, (since - control_start).to_seconds());
}

bool EpisodeTracker::pressed(const world::WorldFrame& f, const world::RobotState& holder) const {
  for (const auto& r : f.robots) {
    if (r.team == holder.team) continue;
    if ((r.pos - holder.pos).norm() <= cfg_.press_radius ||
        (r.pos - f.ball->pos).norm() <= cfg_.press_radius)
      return true;
  }
  return false;
}

void EpisodeTracker::track_contacts(const world::WorldFrame& f) {
  if (!f.ball) return;
  for (const auto& r : f.robots) {
    if (!ball_on_dribbler(r, f.ball->pos, cfg_)) continue;
    ContactStretch& cs = contact_[slot(r.team, r.id)];
    if (!cs.any || f.time - cs.last > Duration::seconds(cfg_.holder_gap)) {
      cs.since = f.time;
      cs.frames = 0;
    }
    cs.last = f.time;
    ++cs.frames;
    cs.any = true;
  }
}

void EpisodeTracker::open_episode(const world::WorldFrame& f, const RobotId& holder,
                                  bool set_piece) {
  Open o;
  o.ep.robot = holder;
  o.ep.start = f.time;
  o.ep.set_piece = set_piece;
  o.ball_last = f.ball->pos;
  // A contested ball the robot has had on its dribbler since before the episode opened
  // (two dribblers pinching it, the other robot its holder): the maneuver began then,
  // and those frames were all in contact. K, "kicked almost at once", is timed from it.
  const ContactStretch& cs = contact_[slot(holder.team, holder.id)];
  if (cs.any && f.time - cs.last <= Duration::seconds(cfg_.holder_gap) && cs.since < f.time) {
    if (auto r = f.robot(holder.team, holder.id)) {
      o.controlled = true;
      o.ep.control_start = cs.since;
      o.heading_start = (*r)->heading;
      o.frames = o.contact_frames = cs.frames - (cs.last == f.time ? 1 : 0);
      o.regain = o.contact_since = cs.since;
      o.last_in_hand = o.last_contact_at = cs.last;
      o.any_in_hand = o.any_contact = o.any_handled = true;
      o.handled_since = cs.since;
      o.last_handled = cs.last;
      o.longest_contact = (cs.last - cs.since).to_seconds();
    }
  }
  o.start_frame = f;
  open_ = std::move(o);
}

void EpisodeTracker::follow_maneuver(const world::WorldFrame& f) {
  Open& o = *open_;
  auto r = f.robot(o.ep.robot.team, o.ep.robot.id);
  if (r) {
    const world::RobotState& rs = **r;
    const Eigen::Vector2d rel = f.ball->pos - rs.pos;
    const bool contact = ball_on_dribbler(rs, f.ball->pos, cfg_);
    const bool in_hand = contact || f.ball->vel.norm() <= cfg_.loose_ball_speed;
    const bool handled = contact || (rel.norm() <= cfg_.approach_distance &&
                                     (f.ball->vel - rs.vel).norm() <= cfg_.approach_speed);
    if (handled) {
      if (!o.any_handled || f.time - o.last_handled > Duration::seconds(kHandlingGap))
        o.handled_since = f.time;
      o.last_handled = f.time;
      o.any_handled = true;
    }
    if (!o.controlled && in_hand) {
      o.controlled = true;
      o.ep.control_start = f.time;
      o.ball_last = f.ball->pos;
      o.heading_start = rs.heading;
      o.ball_speed_at_control = f.ball->vel.norm();
    }
    if (o.controlled) {
      track_features(o, f, rs, contact, in_hand);
      // The ball's travel under control (not where a kick sent it), leaving out the steps
      // an opponent in contact pushed robot and ball through: D_R's robot circles a ball
      // that stays put, unless someone shoves the pair.
      if (in_hand) {
        const bool pushed = pressed(f, rs);
        if (!pushed) o.own_move += f.ball->pos - o.ball_last;
        o.ball_last = f.ball->pos;
        ++o.in_hand_frames;
        if (pushed) ++o.pressed_frames;
      }
      ++o.frames;
      if (contact) ++o.contact_frames;
      if (contact && o.last_contact)
        o.ep.contact_turn += std::abs(wrap_angle(rs.heading - o.last_heading));
      o.last_contact = contact;
      o.last_heading = rs.heading;
      o.ep.heading_change =
          std::max(o.ep.heading_change, std::abs(wrap_angle(rs.heading - o.heading_start)));
      const double orbit =
          std::atan2(-rel.y(), -rel.x());  // where the robot stands around the ball
      if (o.orbit_started) o.ep.orbit_angle += std::abs(wrap_angle(orbit - o.last_orbit));
      o.last_orbit = orbit;
      o.orbit_started = true;
      if (in_hand) o.poses.push_back({f.time, rs.heading, rel.norm()});
    }
  }
  o.ep.end = f.time;
}

void EpisodeTracker::track_features(Open& o, const world::WorldFrame& f,
                                    const world::RobotState& rs, bool contact, bool in_hand) const {
  const Duration gap = Duration::seconds(cfg_.holder_gap);
  if (in_hand) {
    if (!o.any_in_hand) o.ball_first = f.ball->pos;
    if (!o.any_in_hand || f.time - o.last_in_hand > gap) o.regain = f.time;
    if (o.any_in_hand && !pressed(f, rs)) o.ball_path += (f.ball->pos - o.ball_last).norm();
    o.last_in_hand = f.time;
    o.any_in_hand = true;
  }
  if (contact) {
    if (!o.any_contact || f.time - o.last_contact_at > gap) o.contact_since = f.time;
    o.last_contact_at = f.time;
    o.any_contact = true;
    o.longest_contact = std::max(o.longest_contact, (f.time - o.contact_since).to_seconds());
    o.speed_contact_sum += rs.vel.norm();
    o.speed_contact_max = std::max(o.speed_contact_max, rs.vel.norm());
    o.omega_contact_sum += std::abs(rs.omega);
    ++o.speed_contact_frames;
  }
  if (o.robot_seen) o.robot_path += (rs.pos - o.robot_last).norm();
  if (!o.robot_seen) o.robot_first = rs.pos;
  o.robot_last = rs.pos;
  o.robot_seen = true;
  double closest = kFarOpponent;
  for (const auto& r : f.robots)
    if (r.team != rs.team) closest = std::min(closest, (r.pos - f.ball->pos).norm());
  o.opp_min = std::min(o.opp_min, closest);
  o.opp_sum += closest;
  ++o.opp_frames;
}

void EpisodeTracker::update(const world::WorldFrame& f, const std::optional<RobotId>& holder,
                            bool set_piece) {
  now_ = f.time;
  track_contacts(f);
  // Another robot ends the episode at once; nobody, only after a gap (the ball hopping
  // off the dribbler for a frame or two does not end the maneuver).
  if (open_ && !(holder && *holder == open_->ep.robot) &&
      (holder || f.time - open_->last_held > Duration::seconds(cfg_.holder_gap))) {
    close(f.time);
  }
  if (holder && !open_ && f.ball) open_episode(f, *holder, set_piece);
  if (open_ && holder && *holder == open_->ep.robot) open_->last_held = f.time;
  if (open_ && f.ball && open_->last_held == f.time) follow_maneuver(f);
  // Closed episodes that saw no kick in time ended by losing the ball.
  // A kick shorter than a pass (a touch) never gets an outcome: stop waiting at some point.
  for (auto& c : closed_) {
    const double waited = (f.time - c.closed_at).to_seconds();
    if (waited > (c.ep.end_reason == EpisodeEnd::kKicked ? cfg_.await_pass : cfg_.await_kick))
      c.awaiting_pass = false;
  }
}

void EpisodeTracker::close(Timestamp now) {
  Open& o = *open_;
  if (!o.controlled) o.ep.control_start = o.ep.end;
  o.ep.contact_fraction = o.frames > 0 ? static_cast<double>(o.contact_frames) / o.frames : 0;
  o.ep.ball_displacement = o.own_move.norm();
  o.ep.contested_share =
      o.in_hand_frames > 0 ? static_cast<double>(o.pressed_frames) / o.in_hand_frames : 0;
  o.ep.set_after = set_after(o.poses, o.ep.control_start, cfg_);
  o.ep.end_reason = EpisodeEnd::kLost;
  SkillFeatures& x = o.ep.features;
  using F = SkillFeature;
  x[F::kBallDisplacement] = o.ep.ball_displacement;
  x[F::kBallPath] = o.ball_path;
  x[F::kBallStraightness] = o.ball_path > 1e-3 ? o.ep.ball_displacement / o.ball_path : 0;
  x[F::kBallRawDisplacement] = o.any_in_hand ? (o.ball_last - o.ball_first).norm() : 0;
  x[F::kHeadingChange] = o.ep.heading_change;
  x[F::kOrbitAngle] = o.ep.orbit_angle;
  x[F::kContactTurn] = o.ep.contact_turn;
  x[F::kContestedShare] = o.ep.contested_share;
  x[F::kRobotPath] = o.robot_path;
  x[F::kRobotSpeedContact] =
      o.speed_contact_frames > 0 ? o.speed_contact_sum / o.speed_contact_frames : 0;
  x[F::kOpponentMin] = o.opp_min;
  x[F::kOpponentMean] = o.opp_frames > 0 ? o.opp_sum / o.opp_frames : kFarOpponent;
  x[F::kLongestContact] = o.longest_contact;
  x[F::kSetPiece] = o.ep.set_piece ? 1 : 0;
  x[F::kRobotDisplacement] = o.robot_seen ? (o.robot_last - o.robot_first).norm() : 0;
  x[F::kOmegaContact] =
      o.speed_contact_frames > 0 ? o.omega_contact_sum / o.speed_contact_frames : 0;
  x[F::kSpeedContactMax] = o.speed_contact_max;
  x[F::kBallSpeedAtControl] = o.ball_speed_at_control;
  Closed c;
  c.ep = o.ep;
  c.start_frame = std::move(o.start_frame);
  c.closed_at = now;
  c.awaiting_pass = true;
  c.regain = o.any_in_hand ? o.regain : o.ep.control_start;
  c.contact_since = o.contact_since;
  c.last_contact_at = o.last_contact_at;
  c.any_contact = o.any_contact;
  c.handled_since = o.any_handled ? o.handled_since : o.ep.control_start;
  label(c);
  closed_.push_back(std::move(c));
  open_.reset();
}

void EpisodeTracker::label(Closed& c) const {
  PossessionEpisode& e = c.ep;
  SkillFeatures& x = e.features;
  using F = SkillFeature;
  const Timestamp from = std::max(e.control_start, std::min(c.regain, e.end));
  x[F::kDuration] = (e.end - e.control_start).to_seconds();
  x[F::kApproach] = std::max(0.0, (e.control_start - e.start).to_seconds());
  x[F::kContactFraction] = e.contact_fraction;
  x[F::kSetAfter] = e.set_after;
  x[F::kSinceRegain] = std::max(0.0, (e.end - from).to_seconds());
  x[F::kSinceHandled] = std::max(0.0, (e.end - c.handled_since).to_seconds());
  x[F::kContactTime] = e.contact_fraction * x[F::kDuration];
  // The run on the dribbler still going at the end (a short break, within the holder gap,
  // does not end it).
  const bool run_to_end =
      c.any_contact && e.end - c.last_contact_at <= Duration::seconds(cfg_.holder_gap);
  x[F::kLastContact] =
      run_to_end
          ? std::max(0.0, (std::min(c.last_contact_at, e.end) - c.contact_since).to_seconds())
          : 0;
  const ObservedSkill rules = classify(e, cfg_);
  e.observed = rules;
  e.confidence = 1;
  const bool kicked = e.end_reason == EpisodeEnd::kKicked;
  if (rules == ObservedSkill::kNone || !model_) return;
  if (!kicked && x[F::kDuration] <= cfg_.kick_at_once) return;
  const SkillModel::Prediction p = model_->predict(x);
  e.observed = p.skill;
  e.confidence = p.probability;
}

void EpisodeTracker::on_kick(const KickEvent& k) {
  auto matches = [&](const PossessionEpisode& e) {
    return e.robot == k.kicker && k.time >= e.start - Duration::seconds(cfg_.kick_match_slack) &&
           k.time <= e.end + Duration::seconds(cfg_.kick_match_slack);
  };
  if (open_ && matches(open_->ep)) close(now_);
  for (auto it = closed_.rbegin(); it != closed_.rend(); ++it) {
    if (it->ep.end_reason == EpisodeEnd::kLost && matches(it->ep)) {
      it->ep.end_reason = EpisodeEnd::kKicked;
      it->ep.end = std::min(it->ep.end, k.time);
      it->ep.control_start = std::min(it->ep.control_start, it->ep.end);
      label(*it);
      it->awaiting_pass = true;
      return;
    }
  }
}

void EpisodeTracker::on_pass(const PassEvent& p, std::size_t index) {
  for (auto& c : closed_) {
    if (c.ep.end_reason == EpisodeEnd::kKicked && !c.ep.pass_index && c.ep.robot == p.kick.kicker &&
        p.kick.time <= c.ep.end + Duration::seconds(cfg_.kick_match_slack) &&
        p.kick.time >= c.ep.start - Duration::seconds(cfg_.kick_match_slack)) {
      c.ep.pass_index = index;
      c.pass = p;
      c.awaiting_pass = false;
      return;
    }
  }
}

void EpisodeTracker::flush() {
  if (open_) close(now_);
  for (auto& c : closed_) c.awaiting_pass = false;
}

std::vector<PossessionEpisode> EpisodeTracker::take_done() {
  std::vector<PossessionEpisode> out;
  // Keep start order: release only the leading episodes that are complete.
  std::size_t n = 0;
  while (n < closed_.size() && !closed_[n].awaiting_pass) ++n;
  for (std::size_t i = 0; i < n; ++i) {
    if (evaluate_) {
      const auto& pass = closed_[i].pass;
      evaluate_(closed_[i].start_frame, pass ? &*pass : nullptr, closed_[i].ep);
    }
    out.push_back(std::move(closed_[i].ep));
  }
  closed_.erase(closed_.begin(), closed_.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

}  // namespace skillscope::analyzers
