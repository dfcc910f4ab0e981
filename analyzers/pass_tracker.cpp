#include "analyzers/pass_tracker.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/world/game_events.h"

namespace skillscope::analyzers {
namespace {

std::uint32_t score_of(const world::RefereeState& r, world::TeamColor t) {
  return t == world::TeamColor::kYellow ? r.yellow.score : r.blue.score;
}

// Does the kick line from p along `dir` cross the goal line at x = side * L/2 inside the
// mouth (widened by margin)?
bool aims_at_goal(const Eigen::Vector2d& p, double dir, int side, const world::FieldGeometry& f,
                  double margin) {
  const Eigen::Vector2d d(std::cos(dir), std::sin(dir));
  const double gx = side * f.length / 2;
  if (d.x() * side <= 1e-6) return false;  // not heading toward that goal line
  const double s = (gx - p.x()) / d.x();
  if (s < 0) return false;
  const double y = p.y() + s * d.y();
  return std::abs(y) <= f.goal_width / 2 + margin;
}

// The outcome of a pass that `who` got: the kicker's own touch is "other".
PassOutcome reception_outcome(const RobotId& who, const RobotId& kicker) {
  if (who == kicker) return PassOutcome::kOther;
  return who.team == kicker.team ? PassOutcome::kCompleted : PassOutcome::kIntercepted;
}

}  // namespace

// A teammate ahead of the kick and close to its line is the likely receiver.
static bool teammate_on_lane(const KickEvent& k, const world::WorldFrame& f, double lane,
                             double min_ahead) {
  const Eigen::Vector2d d(std::cos(k.direction), std::sin(k.direction));
  for (const auto& r : f.robots) {
    if (r.team != k.kicker.team || r.id == k.kicker.id) continue;
    const Eigen::Vector2d rel = r.pos - k.position;
    const double along = rel.dot(d);
    if (along > min_ahead && std::abs(rel.x() * d.y() - rel.y() * d.x()) < lane) return true;
  }
  return false;
}

void PassTracker::start(const KickEvent& kick, const world::WorldFrame& frame,
                        const FieldSides& sides) {
  const world::FieldGeometry& field = frame.field;
  if (active_) {
    // Another robot kicked the ball in flight: it received the pass (a one-touch pass can
    // turn the ball before its velocity shows a reception near the robot).
    const RobotId prev = active_->pass.kick.kicker;
    const std::optional<RobotId> receiver =
        kick.kicker == prev ? std::nullopt : std::optional<RobotId>(kick.kicker);
    finish(reception_outcome(kick.kicker, prev), receiver, kick.time, kick.position);
  }
  Active a;
  a.pass.kick = kick;
  a.attacked_side = sides.attacked_side(kick.kicker.team);
  if (a.attacked_side) {
    a.pass.shot =
        aims_at_goal(kick.position, kick.direction, *a.attacked_side, field, cfg_.shot_margin);
  } else {  // sides unknown: a kick at either goal mouth counts as a shot
    a.pass.shot = aims_at_goal(kick.position, kick.direction, 1, field, cfg_.shot_margin) ||
                  aims_at_goal(kick.position, kick.direction, -1, field, cfg_.shot_margin);
  }
  if (a.pass.shot && teammate_on_lane(kick, frame, cfg_.lane_width, cfg_.lane_min_ahead))
    a.pass.shot = false;
  a.last_time = kick.time;
  a.last_ball = kick.position;
  active_ = a;
}

void PassTracker::finish(PassOutcome outcome, std::optional<RobotId> receiver, Timestamp t,
                         const Eigen::Vector2d& where) {
  PassEvent p = active_->pass;
  active_.reset();
  p.outcome = outcome;
  p.receiver = receiver;
  p.end_time = t;
  p.end_position = where;
  p.length = (where - p.kick.position).norm();
  if (outcome == PassOutcome::kGoal || outcome == PassOutcome::kOwnGoal) {
    pending_goal_ = p;
    return;
  }
  emit(std::move(p));
}

void PassTracker::emit(PassEvent p) {
  const bool left_field =
      p.outcome == PassOutcome::kOutGoalLine || p.outcome == PassOutcome::kOutTouchLine ||
      p.outcome == PassOutcome::kGoal || p.outcome == PassOutcome::kShotMissed ||
      p.outcome == PassOutcome::kOwnGoal;
  if (p.length < cfg_.min_length && !left_field) return;  // a touch, not a pass
  done_.push_back(std::move(p));
}

void PassTracker::confirm_pending_goal(const world::WorldFrame& f) {
  const auto kicker_team = pending_goal_->kick.kicker.team;
  const auto team =
      pending_goal_->outcome == PassOutcome::kOwnGoal ? world::opponent(kicker_team) : kicker_team;
  bool confirmed = score_before_ && score_of(f.referee, team) > *score_before_;
  for (const auto& e : f.referee.new_events)
    confirmed = confirmed || (world::is_goal(e) && world::event_team(e) == team);
  const bool expired = f.time - pending_goal_->end_time > Duration::seconds(cfg_.goal_event_window);
  if (confirmed || expired) {
    pending_goal_->goal_confirmed = confirmed;
    emit(*std::exchange(pending_goal_, std::nullopt));
    score_before_.reset();
  }
}

const world::RobotState* PassTracker::nearest_receiver(const world::WorldFrame& f, const Active& a,
                                                       double since) const {
  const Eigen::Vector2d ball = f.ball->pos;
  const world::RobotState* best = nullptr;
  double best_d = cfg_.receive_radius;
  for (const auto& r : f.robots) {
    const double d = (r.pos - ball).norm();
    if (d > best_d) continue;
    if (r.robot_id() == a.pass.kick.kicker && since < cfg_.kicker_grace) continue;
    best = &r;
    best_d = d;
  }
  return best;
}

Eigen::Vector2d PassTracker::trail_velocity(Active& a, const world::WorldFrame& f) const {
  const Eigen::Vector2d ball = f.ball->pos;
  a.trail.emplace_back(f.time, ball);
  while (a.trail.size() > 2 && f.time - a.trail[1].first >= Duration::seconds(cfg_.velocity_window))
    a.trail.pop_front();
  Eigen::Vector2d vel = f.ball->vel;
  if (const double span = (f.time - a.trail.front().first).to_seconds();
      span >= cfg_.velocity_min_span) {
    vel = (ball - a.trail.front().second) / span;
  }
  return vel;
}

bool PassTracker::try_reception(const world::WorldFrame& f, Active& a, const Eigen::Vector2d& vel) {
  const Eigen::Vector2d ball = f.ball->pos;
  const auto who = a.candidate->robot;
  const auto rs = f.robot(who.team, who.id);
  const double d = rs ? ((*rs)->pos - ball).norm() : 1e9;
  const Eigen::Vector2d in = a.candidate->incoming;
  const double turn = in.norm() > cfg_.turn_min_speed && vel.norm() > cfg_.turn_min_speed
                          ? std::acos(std::clamp(in.dot(vel) / (in.norm() * vel.norm()), -1.0, 1.0))
                          : 0.0;
  const bool changed = vel.norm() < cfg_.receive_slowdown * in.norm() || turn > cfg_.receive_turn ||
                       vel.norm() < cfg_.stop_speed;
  if (d <= cfg_.receive_radius + cfg_.receive_slack && changed) {
    finish(reception_outcome(who, a.pass.kick.kicker), who, f.time, ball);
    return true;
  }
  if (d > cfg_.receive_radius + cfg_.receive_slack) a.candidate.reset();  // it ran past unchanged
  return false;
}

bool PassTracker::try_out_of_field(const world::WorldFrame& f, const Active& a) {
  const Eigen::Vector2d ball = f.ball->pos;
  const RobotId kicker = a.pass.kick.kicker;
  const double r = f.field.ball_radius;
  if (std::abs(ball.x()) > f.field.length / 2 + r) {
    const int side = ball.x() > 0 ? 1 : -1;
    const bool in_mouth = std::abs(ball.y()) <= f.field.goal_width / 2;
    if (in_mouth) {
      const bool own = a.attacked_side && *a.attacked_side != side;
      score_before_ = score_of(f.referee, own ? world::opponent(kicker.team) : kicker.team);
      finish(own ? PassOutcome::kOwnGoal : PassOutcome::kGoal, std::nullopt, f.time, ball);
      return true;
    }
    finish(a.pass.shot ? PassOutcome::kShotMissed : PassOutcome::kOutGoalLine, std::nullopt, f.time,
           ball);
    return true;
  }
  if (std::abs(ball.y()) > f.field.width / 2 + r) {
    finish(a.pass.shot ? PassOutcome::kShotMissed : PassOutcome::kOutTouchLine, std::nullopt,
           f.time, ball);
    return true;
  }
  return false;
}

bool PassTracker::try_stopped(const world::WorldFrame& f, Active& a) {
  if (f.ball->vel.norm() < cfg_.stop_speed) {
    if (!a.slow_since) a.slow_since = f.time;
    if (f.time - *a.slow_since >= Duration::seconds(cfg_.stop_time)) {
      finish(PassOutcome::kOther, std::nullopt, f.time, f.ball->pos);
      return true;
    }
  } else {
    a.slow_since.reset();
  }
  return false;
}

void PassTracker::update(const world::WorldFrame& f) {
  if (pending_goal_) confirm_pending_goal(f);
  if (!active_ || !f.ball || f.time < active_->pass.kick.time) return;
  Active& a = *active_;
  const Eigen::Vector2d ball = f.ball->pos;
  const double since = (f.time - a.pass.kick.time).to_seconds();
  a.last_time = f.time;
  a.last_ball = ball;

  // The nearest eligible robot within reach is the candidate receiver.
  const world::RobotState* best = nearest_receiver(f, a, since);
  // Velocity over the last velocity_window of positions (the fused velocity until there are some).
  const Eigen::Vector2d vel = trail_velocity(a, f);
  // Nobody receives a ball that has not left the kicker yet (an opponent pressing the
  // kicker is beside the still ball at the contact frame).
  if (!a.launched && (ball - a.pass.kick.position).norm() >= cfg_.launch_distance)
    a.launched = true;
  if (!a.launched) best = nullptr;
  if (best && (!a.candidate || !(a.candidate->robot == best->robot_id()))) {
    a.candidate = Active::Candidate{best->robot_id(), a.last_vel};
  }
  // Each step below may finish the pass, after which `a` is gone.
  if (a.candidate && try_reception(f, a, vel)) return;
  a.last_vel = vel;
  if (try_out_of_field(f, a) || try_stopped(f, a)) return;
  if (since > cfg_.max_duration) finish(PassOutcome::kOther, std::nullopt, f.time, ball);
}

void PassTracker::flush() {
  if (active_) finish(PassOutcome::kOther, std::nullopt, active_->last_time, active_->last_ball);
  if (pending_goal_) emit(*std::exchange(pending_goal_, std::nullopt));
}

}  // namespace skillscope::analyzers
