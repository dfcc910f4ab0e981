#include "core/sim/match/match_referee.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {

world::GameEventInfo game_event(int type, std::optional<world::TeamColor> team,
                                const Eigen::Vector2d& where) {
  world::GameEventInfo ev;
  ev.type = type;
  ev.by_team = team ? world::wire_team(*team) : 0;
  ev.has_location = true;
  ev.x = where.x();
  ev.y = where.y();
  return ev;
}

}  // namespace

MatchReferee::MatchReferee(const world::FieldGeometry& field, const MatchRules& rules)
    : field_(field), rules_(rules) {
  state_.known = true;
  state_.stage = world::Stage::kNormalFirstHalf;
  state_.yellow.name = "Sim Yellow";
  state_.blue.name = "Sim Blue";
  state_.blue_on_positive_half = false;
  stage_end_ = rules_.stage_duration;
  state_.stage_time_left_us = std::llround(rules_.stage_duration * 1e6);
  command(world::Command::kStop, 0);
  phase_end_ = rules_.first_stop;
  placement_ = Eigen::Vector2d::Zero();
  state_.next_command = next_command();
}

void MatchReferee::resume(const world::RefereeState& logged) {
  using world::Command;
  state_ = logged;
  state_.known = true;
  state_.stage = world::Stage::kNormalFirstHalf;  // play: the logged stage's clock is not run
  state_.new_events.clear();
  Command c = logged.command;
  const bool waiting =
      c == Command::kStop || c == Command::kBallPlacementYellow || c == Command::kBallPlacementBlue;
  if (waiting && logged.next_command) {
    c = *logged.next_command;
  } else if (c == Command::kBallPlacementYellow) {
    c = Command::kDirectFreeYellow;  // the placing team takes the free kick
  } else if (c == Command::kBallPlacementBlue) {
    c = Command::kDirectFreeBlue;
  }
  restart_team_.reset();
  switch (c) {
    case Command::kDirectFreeYellow:
    case Command::kIndirectFreeYellow:
    case Command::kPrepareKickoffYellow:
      restart_team_ = world::TeamColor::kYellow;
      c = Command::kDirectFreeYellow;
      break;
    case Command::kDirectFreeBlue:
    case Command::kIndirectFreeBlue:
    case Command::kPrepareKickoffBlue:
      restart_team_ = world::TeamColor::kBlue;
      c = Command::kDirectFreeBlue;
      break;
    case Command::kNormalStart:
      if (logged.running) break;
      [[fallthrough]];
    default: c = Command::kForceStart; break;
  }
  command(c, 0);
  state_.designated_position.reset();
  state_.next_command.reset();
  phase_ = MatchPhase::kRunning;
  pending_.reset();
  placement_.reset();
  slow_since_.reset();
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
  place_by_hand_ = false;
  slow_since_.reset();
}

void MatchReferee::call(double t, double duration, Next next, std::optional<world::TeamColor> team,
                        std::optional<Eigen::Vector2d> placement,
                        std::optional<world::GameEventInfo> event) {
  if (event) event->created = Timestamp::from_seconds(t);
  pending_ = Pending{t + rules_.call_delay, duration, next, team, placement, event};
}

std::optional<world::Command> MatchReferee::next_command() const {
  using world::Command;
  const bool blue = restart_team_ == world::TeamColor::kBlue;
  if (phase_ == MatchPhase::kPrepareKickoff) return Command::kNormalStart;
  if (phase_ != MatchPhase::kStop && phase_ != MatchPhase::kPlacement) return std::nullopt;
  switch (next_) {
    case Next::kKickoff:
      return blue ? Command::kPrepareKickoffBlue : Command::kPrepareKickoffYellow;
    case Next::kFreeKick: return blue ? Command::kDirectFreeBlue : Command::kDirectFreeYellow;
    case Next::kForceStart: return Command::kForceStart;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> MatchReferee::update(double t, const world::BallState& ball,
                                                    std::optional<world::TeamColor> last_touch,
                                                    double ball_clearance) {
  state_.new_events.clear();
  auto place = follow_stages(t);
  // Before the second half's kick-off its time does not run; after the game none is left.
  const double left = state_.stage == world::Stage::kNormalSecondHalfPre ? rules_.stage_duration
                      : state_.stage == world::Stage::kPostGame          ? 0.0
                                                                         : stage_end_ - t;
  state_.stage_time_left_us = std::llround(left * 1e6);
  if (phase_ != MatchPhase::kHalt && !place) place = step(t, ball, last_touch, ball_clearance);
  state_.next_command = next_command();
  return place;
}

world::TeamColor MatchReferee::attacks_positive() const {
  // Blue on the positive half defends the +x goal.
  return state_.blue_on_positive_half.value_or(false) ? world::TeamColor::kYellow
                                                      : world::TeamColor::kBlue;
}

std::optional<Eigen::Vector2d> MatchReferee::follow_stages(double t) {
  using world::Stage;
  if (t < stage_end_) return std::nullopt;
  if (state_.stage == Stage::kNormalFirstHalf) {
    // The half is over, whatever was going on (a call not yet announced is dropped, as a
    // game controller ends the stage): HALT for the break.
    pending_.reset();
    state_.designated_position.reset();
    state_.stage = Stage::kNormalHalfTime;
    stage_end_ = t + rules_.half_time;
    command(world::Command::kHalt, t);
    phase_ = MatchPhase::kHalt;
    phase_end_ = stage_end_;
    return std::nullopt;
  }
  if (state_.stage == Stage::kNormalHalfTime) {
    // The second half: the teams switch sides and the team that did not kick off the
    // first half kicks off; the ball goes to the centre mark.
    state_.stage = Stage::kNormalSecondHalfPre;
    state_.blue_on_positive_half = !state_.blue_on_positive_half.value_or(false);
    stop(t, rules_.side_change_stop, Next::kKickoff,
         first_kickoff_ == world::TeamColor::kBlue ? world::TeamColor::kYellow
                                                   : world::TeamColor::kBlue,
         std::nullopt);
    stage_end_ = std::numeric_limits<double>::infinity();  // set at the kick-off
    return Eigen::Vector2d::Zero();
  }
  if (state_.stage == Stage::kNormalSecondHalf) {
    pending_.reset();
    state_.designated_position.reset();
    state_.stage = Stage::kPostGame;
    command(world::Command::kHalt, t);
    phase_ = MatchPhase::kHalt;
    stage_end_ = std::numeric_limits<double>::infinity();
    return std::nullopt;
  }
  return std::nullopt;
}

void MatchReferee::announce(world::GameEventInfo e, double t) {
  e.created = Timestamp::from_seconds(t);
  e.received = Timestamp::from_seconds(t);
  state_.new_events.push_back(std::move(e));
}

void MatchReferee::crash(double t, const RobotId& violator, const RobotId& victim,
                         const Eigen::Vector2d& where, double speed) {
  world::GameEventInfo e = game_event(world::game_event::kBotCrashUnique, violator.team, where);
  e.by_bot = violator.id;
  e.victim_bot = victim.id;
  e.crash_speed = speed;
  (violator.team == world::TeamColor::kBlue ? state_.blue : state_.yellow).fouls += 1;
  announce(std::move(e), t);
}

void MatchReferee::restart(double t) {
  if (next_ == Next::kKickoff) {
    command(*restart_team_ == world::TeamColor::kBlue ? world::Command::kPrepareKickoffBlue
                                                      : world::Command::kPrepareKickoffYellow,
            t);
    phase_ = MatchPhase::kPrepareKickoff;
    phase_end_ = t + rules_.kickoff_prepare;
  } else if (next_ == Next::kFreeKick) {
    command(*restart_team_ == world::TeamColor::kBlue ? world::Command::kDirectFreeBlue
                                                      : world::Command::kDirectFreeYellow,
            t);
    phase_ = MatchPhase::kRunning;
  } else {
    command(world::Command::kForceStart, t);
    phase_ = MatchPhase::kRunning;
  }
}

std::optional<Eigen::Vector2d> MatchReferee::end_stop(double t, const world::BallState& ball) {
  const auto spot = std::exchange(placement_, std::nullopt);
  const bool by_hand = std::exchange(place_by_hand_, false);
  if (spot && !by_hand && restart_team_ && (ball.pos - *spot).norm() > rules_.placement_tolerance) {
    // The team to restart carries the ball there, as in a game controller's match.
    command(*restart_team_ == world::TeamColor::kBlue ? world::Command::kBallPlacementBlue
                                                      : world::Command::kBallPlacementYellow,
            t);
    state_.designated_position = *spot;
    phase_ = MatchPhase::kPlacement;
    phase_end_ = t + rules_.placement_timeout;
    placement_start_ = t;
    placement_from_ = ball.pos;
    return std::nullopt;
  }
  restart(t);
  return by_hand ? spot : std::nullopt;
}

std::optional<Eigen::Vector2d> MatchReferee::follow_placement(double t,
                                                              const world::BallState& ball,
                                                              double ball_clearance) {
  const Eigen::Vector2d spot = *state_.designated_position;
  const double off = (ball.pos - spot).norm();
  const bool placed = off <= rules_.placement_tolerance && ball.vel.norm() < rules_.stall_speed &&
                      ball_clearance >= rules_.placement_clearance;
  if (!placed && t < phase_end_) return std::nullopt;
  world::GameEventInfo e = game_event(
      placed ? world::game_event::kPlacementSucceeded : world::game_event::kPlacementFailed,
      restart_team_, ball.pos);
  e.has_location = false;
  e.precision = off;
  if (placed) {
    e.time_taken = t - placement_start_;
  } else {
    (*restart_team_ == world::TeamColor::kBlue ? state_.blue : state_.yellow).placement_failures +=
        1;
  }
  announce(std::move(e), t);
  state_.designated_position.reset();
  // A short STOP, then the restart; after a failure the referee puts the ball there.
  stop(t, rules_.stop_time, next_, restart_team_, placed ? std::nullopt : std::optional(spot));
  place_by_hand_ = !placed;
  return std::nullopt;
}

std::optional<Eigen::Vector2d> MatchReferee::step(double t, const world::BallState& ball,
                                                  std::optional<world::TeamColor> last_touch,
                                                  double ball_clearance) {
  std::optional<Eigen::Vector2d> place;
  if (pending_) {
    if (t < pending_->at) return place;  // the call is made; the STOP is on its way
    Pending pc = *pending_;
    pending_.reset();
    if (pc.event) {
      if (world::is_goal(*pc.event)) {
        (pc.event->by_team == world::wire_team(world::TeamColor::kBlue) ? state_.blue.score
                                                                        : state_.yellow.score) += 1;
      }
      pc.event->received = Timestamp::from_seconds(t);
      state_.new_events.push_back(*pc.event);
    }
    stop(t, pc.duration, pc.next, pc.team, pc.placement);
    return place;
  }
  if (phase_ == MatchPhase::kStop && t >= phase_end_) return end_stop(t, ball);
  if (phase_ == MatchPhase::kPlacement) return follow_placement(t, ball, ball_clearance);
  if (phase_ == MatchPhase::kPrepareKickoff && t >= phase_end_) {
    command(world::Command::kNormalStart, t);
    phase_ = MatchPhase::kRunning;
    if (state_.stage == world::Stage::kNormalSecondHalfPre) {
      state_.stage = world::Stage::kNormalSecondHalf;
      stage_end_ = t + rules_.stage_duration;
    }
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
      // A ball over the +x goal line is a goal of the team attacking +x (blue in the first
      // half).
      const world::TeamColor scorer =
          p.x() > 0 ? attacks_positive() : world::opponent(attacks_positive());
      calls_.push_back({t, RefereeCall::Kind::kGoal, scorer, p});
      call(t, rules_.goal_stop, Next::kKickoff, world::opponent(scorer), Eigen::Vector2d::Zero(),
           game_event(world::game_event::kGoal, scorer, p));
      return place;
    }
    calls_.push_back({t, RefereeCall::Kind::kOutGoalLine, last_touch, p});
    const double y = std::clamp(p.y(), -hy + rules_.placement_inset, hy - rules_.placement_inset);
    const double x = (p.x() > 0 ? 1 : -1) * (hx - rules_.placement_inset);
    call(t, rules_.stop_time, Next::kFreeKick, other(last_touch), Eigen::Vector2d(x, y),
         game_event(world::game_event::kBallLeftFieldGoalLine, last_touch, p));
    return place;
  }
  if (std::abs(p.y()) > hy + r) {
    calls_.push_back({t, RefereeCall::Kind::kOutTouchLine, last_touch, p});
    const double x = std::clamp(p.x(), -hx + rules_.placement_inset, hx - rules_.placement_inset);
    const double y = (p.y() > 0 ? 1 : -1) * (hy - rules_.placement_inset);
    call(t, rules_.stop_time, Next::kFreeKick, other(last_touch), Eigen::Vector2d(x, y),
         game_event(world::game_event::kBallLeftFieldTouchLine, last_touch, p));
    return place;
  }
  if (ball.vel.norm() < rules_.stall_speed) {
    if (!slow_since_) slow_since_ = t;
    if (t - *slow_since_ >= rules_.stall_time) {
      calls_.push_back({t, RefereeCall::Kind::kStall, last_touch, p});
      call(t, rules_.stop_time, Next::kForceStart, std::nullopt, std::nullopt,
           game_event(world::game_event::kNoProgressInGame, std::nullopt, p));
    }
  } else {
    slow_since_.reset();
  }
  return place;
}

}  // namespace skillscope::sim
