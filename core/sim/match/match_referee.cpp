#include "core/sim/match/match_referee.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/world/game_events.h"

namespace skillscope::sim {

const char* call_name(RefereeCall::Kind k) {
  switch (k) {
    case RefereeCall::Kind::kGoal: return "goal";
    case RefereeCall::Kind::kOutTouchLine: return "out_touch_line";
    case RefereeCall::Kind::kOutGoalLine: return "out_goal_line";
    case RefereeCall::Kind::kStall: return "stall";
  }
  return "stall";
}

MatchReferee::MatchReferee(const world::FieldGeometry& field, const MatchRules& rules)
    : field_(field), rules_(rules) {
  state_.known = true;
  state_.stage = world::Stage::kNormalFirstHalf;
  state_.yellow.name = "Sim Yellow";
  state_.blue.name = "Sim Blue";
  state_.blue_on_positive_half = false;
  command(world::Command::kStop, 0);
  phase_end_ = rules_.first_stop;
  placement_ = Eigen::Vector2d::Zero();
}

void MatchReferee::command(world::Command c, double t) {
  state_.command = c;
  ++state_.command_counter;
  state_.command_time = Timestamp::from_seconds(t);
  state_.running = c == world::Command::kNormalStart || c == world::Command::kForceStart ||
                   c == world::Command::kDirectFreeYellow || c == world::Command::kDirectFreeBlue;
}

void MatchReferee::stop(double t, double duration, Next next, std::optional<world::TeamColor> team,
                        std::optional<Eigen::Vector2d> placement) {
  command(world::Command::kStop, t);
  phase_ = MatchPhase::kStop;
  phase_end_ = t + duration;
  next_ = next;
  restart_team_ = team;
  placement_ = placement;
  slow_since_.reset();
}

void MatchReferee::call(double t, double duration, Next next, std::optional<world::TeamColor> team,
                        std::optional<Eigen::Vector2d> placement, std::optional<world::TeamColor> scorer,
                        Eigen::Vector2d where) {
  pending_ = Pending{t + rules_.call_delay, duration, next, team, placement, scorer, where};
}

std::optional<Eigen::Vector2d> MatchReferee::update(double t, const world::BallState& ball,
                                                    std::optional<world::TeamColor> last_touch) {
  state_.new_events.clear();
  std::optional<Eigen::Vector2d> place;
  if (pending_) {
    if (t < pending_->at) return place;  // the call is made; the STOP is on its way
    const Pending pc = *pending_;
    pending_.reset();
    if (pc.scorer) {
      (*pc.scorer == world::TeamColor::kBlue ? state_.blue.score : state_.yellow.score) += 1;
      world::GameEventInfo ev;
      ev.type = world::game_event::kGoal;
      ev.by_team = world::wire_team(*pc.scorer);
      ev.has_location = true;
      ev.x = pc.where.x();
      ev.y = pc.where.y();
      ev.received = Timestamp::from_seconds(t);
      state_.new_events.push_back(ev);
    }
    stop(t, pc.duration, pc.next, pc.team, pc.placement);
    return place;
  }
  if (phase_ == MatchPhase::kStop && t >= phase_end_) {
    place = std::exchange(placement_, std::nullopt);
    if (next_ == Next::kKickoff) {
      command(*restart_team_ == world::TeamColor::kBlue ? world::Command::kPrepareKickoffBlue
                                                        : world::Command::kPrepareKickoffYellow, t);
      phase_ = MatchPhase::kPrepareKickoff;
      phase_end_ = t + rules_.kickoff_prepare;
    } else if (next_ == Next::kFreeKick) {
      command(*restart_team_ == world::TeamColor::kBlue ? world::Command::kDirectFreeBlue
                                                        : world::Command::kDirectFreeYellow, t);
      phase_ = MatchPhase::kRunning;
    } else {
      command(world::Command::kForceStart, t);
      phase_ = MatchPhase::kRunning;
    }
    return place;
  }
  if (phase_ == MatchPhase::kPrepareKickoff && t >= phase_end_) {
    command(world::Command::kNormalStart, t);
    phase_ = MatchPhase::kRunning;
    return place;
  }
  if (phase_ != MatchPhase::kRunning) return place;

  const double hx = field_.length / 2, hy = field_.width / 2, r = field_.ball_radius;
  const Eigen::Vector2d p = ball.pos;
  const auto other = [](std::optional<world::TeamColor> c) {
    return c ? world::opponent(*c) : world::TeamColor::kBlue;
  };
  if (std::abs(p.x()) > hx + r) {
    if (std::abs(p.y()) < field_.goal_width / 2) {
      // Blue attacks +x: a ball over the +x goal line is blue's goal.
      const world::TeamColor scorer = p.x() > 0 ? world::TeamColor::kBlue : world::TeamColor::kYellow;
      calls_.push_back({t, RefereeCall::Kind::kGoal, scorer, p});
      call(t, rules_.goal_stop, Next::kKickoff, world::opponent(scorer), Eigen::Vector2d::Zero(), scorer, p);
      return place;
    }
    calls_.push_back({t, RefereeCall::Kind::kOutGoalLine, last_touch, p});
    const double y = std::clamp(p.y(), -hy + rules_.placement_inset, hy - rules_.placement_inset);
    const double x = (p.x() > 0 ? 1 : -1) * (hx - rules_.placement_inset);
    call(t, rules_.stop_time, Next::kFreeKick, other(last_touch), Eigen::Vector2d(x, y));
    return place;
  }
  if (std::abs(p.y()) > hy + r) {
    calls_.push_back({t, RefereeCall::Kind::kOutTouchLine, last_touch, p});
    const double x = std::clamp(p.x(), -hx + rules_.placement_inset, hx - rules_.placement_inset);
    const double y = (p.y() > 0 ? 1 : -1) * (hy - rules_.placement_inset);
    call(t, rules_.stop_time, Next::kFreeKick, other(last_touch), Eigen::Vector2d(x, y));
    return place;
  }
  if (ball.vel.norm() < rules_.stall_speed) {
    if (!slow_since_) slow_since_ = t;
    if (t - *slow_since_ >= rules_.stall_time) {
      calls_.push_back({t, RefereeCall::Kind::kStall, last_touch, p});
      call(t, rules_.stop_time, Next::kForceStart, std::nullopt, std::nullopt);
    }
  } else {
    slow_since_.reset();
  }
  return place;
}

}  // namespace skillscope::sim
