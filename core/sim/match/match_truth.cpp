#include "core/sim/match/match_truth.h"

#include <algorithm>

namespace skillscope::sim {
namespace {

// The outcome of the open kick when the referee makes a call (a stall is kOther).
world::PassOutcome call_outcome(RefereeCall::Kind k) {
  switch (k) {
    case RefereeCall::Kind::kGoal: return world::PassOutcome::kGoal;
    case RefereeCall::Kind::kOutTouchLine: return world::PassOutcome::kOutTouchLine;
    case RefereeCall::Kind::kOutGoalLine: return world::PassOutcome::kOutGoalLine;
    case RefereeCall::Kind::kStall: return world::PassOutcome::kOther;
  }
  return world::PassOutcome::kOther;
}

}  // namespace

void MatchTruth::resolve(world::PassOutcome outcome, std::optional<RobotId> who, double t) {
  if (!open_) return;
  TruthKick& k = kicks_[*open_];
  k.outcome = outcome;
  k.receiver = who;
  k.end_time = t;
  k.end_pos = ball_;
  // A touch that did not take the ball may still send it in: see on_calls.
  deflected_ = who ? open_ : std::nullopt;
  open_.reset();
}

void MatchTruth::on_events(const std::vector<BallEvent>& events, const Eigen::Vector2d& ball) {
  ball_ = ball;
  for (const auto& e : events) {
    last_touch_ = e.robot.team;
    if (e.kind == BallEventKind::kKick) {
      resolve(world::PassOutcome::kOther, std::nullopt,
              e.time);  // kicked again before anyone got it
      TruthKick k;
      k.time = e.time;
      k.kicker = e.robot;
      k.speed = e.speed;
      k.start_pos = ball;
      k.executed_skill = maneuvers_.executed_before_kick(e.robot, e.time);
      kicks_.push_back(k);
      open_ = kicks_.size() - 1;
      dribbling_.reset();
      continue;
    }
    if (open_) {
      const TruthKick& k = kicks_[*open_];
      const bool kicker = e.robot == k.kicker;
      if (!kicker || e.time - k.time > p_.kicker_grace) {
        resolve(kicker ? world::PassOutcome::kOther
                       : (e.robot.team == k.kicker.team ? world::PassOutcome::kCompleted
                                                        : world::PassOutcome::kIntercepted),
                e.robot, e.time);
      }
    }
    if (e.kind == BallEventKind::kDribbleStart || e.kind == BallEventKind::kKick)
      deflected_.reset();
    if (e.kind == BallEventKind::kDribbleStart) {
      if (dribbling_ && dribbling_->team != e.robot.team &&
          e.time - dribble_end_ < p_.steal_window) {
        steals_.push_back({e.time, e.robot, dribbling_->team});
      }
      dribbling_ = e.robot;
      dribble_end_ = 1e18;
    } else if (e.kind == BallEventKind::kDribbleEnd && dribbling_ && e.robot == *dribbling_) {
      dribble_end_ = e.time;
    }
  }
}

void MatchTruth::on_calls(const std::vector<RefereeCall>& calls) {
  for (const auto& c : calls) {
    calls_.push_back(c);
    if (c.kind == RefereeCall::Kind::kGoal && !open_ && deflected_ &&
        c.time - kicks_[*deflected_].end_time <= p_.deflect_window) {
      // The shot was only deflected (a keeper's touch) and went in: a goal for the kick.
      TruthKick& k = kicks_[*deflected_];
      k.outcome = c.team && *c.team != k.kicker.team ? world::PassOutcome::kOwnGoal
                                                     : world::PassOutcome::kGoal;
      k.receiver.reset();
      k.end_time = c.time;
      k.end_pos = c.where;
    }
    deflected_.reset();
    if (c.kind == RefereeCall::Kind::kStall) {
      resolve(world::PassOutcome::kOther, std::nullopt, c.time);
    } else if (c.kind == RefereeCall::Kind::kGoal && open_ && c.team &&
               *c.team != kicks_[*open_].kicker.team) {
      resolve(world::PassOutcome::kOwnGoal, std::nullopt, c.time);  // into the kicker's own goal
    } else {
      resolve(call_outcome(c.kind), std::nullopt, c.time);
    }
    dribbling_.reset();
  }
}

void MatchTruth::on_commands(double t, double dt,
                             const std::vector<std::pair<RobotId, RobotCommand>>& commands,
                             const world::WorldFrame& frame,
                             const std::vector<RobotId>& on_dribbler) {
  maneuvers_.on_step(t, dt, commands, frame, on_dribbler);
  for (const auto& [ref, cmd] : commands) {
    auto it = open_segments_.find(ref);
    if (it != open_segments_.end() && it->second.label == cmd.label) {
      it->second.end = t;
      continue;
    }
    if (it != open_segments_.end()) {
      it->second.end = t;
      segments_.push_back(it->second);
    }
    open_segments_[ref] = Segment{ref, cmd.label, t, t};
  }
}

void MatchTruth::finish(double t) {
  resolve(world::PassOutcome::kOther, std::nullopt, t);
  for (auto& [ref, seg] : open_segments_) {
    seg.end = t;
    segments_.push_back(seg);
  }
  open_segments_.clear();
  std::stable_sort(segments_.begin(), segments_.end(),
                   [](const Segment& a, const Segment& b) { return a.start < b.start; });
}

int MatchTruth::count(world::PassOutcome outcome) const {
  int n = 0;
  for (const auto& k : kicks_) n += k.outcome == outcome;
  return n;
}

nlohmann::ordered_json MatchTruth::to_json(Timestamp start) const {
  using J = nlohmann::ordered_json;
  auto ns = [&](double t) { return (start + Duration::seconds(t)).ns(); };
  auto robot = [](const RobotId& r) { return J{{"team", world::team_name(r.team)}, {"id", r.id}}; };
  J kicks = J::array();
  for (const auto& k : kicks_) {
    kicks.push_back({{"t_ns", ns(k.time)},
                     {"kicker", robot(k.kicker)},
                     {"speed_mps", k.speed},
                     {"outcome", k.outcome ? world::to_string(*k.outcome) : "pending"},
                     {"receiver", k.receiver ? robot(*k.receiver) : J()},
                     {"executed_skill", k.executed_skill ? J(*k.executed_skill) : J()},
                     {"end_t_ns", ns(k.end_time)},
                     {"length_m", (k.end_pos - k.start_pos).norm()}});
  }
  J calls = J::array();
  for (const auto& c : calls_) {
    calls.push_back({{"t_ns", ns(c.time)},
                     {"call", call_name(c.kind)},
                     {"team", c.team ? J(world::team_name(*c.team)) : J()},
                     {"x_m", c.where.x()},
                     {"y_m", c.where.y()}});
  }
  J steals = J::array();
  for (const auto& s : steals_)
    steals.push_back(
        {{"t_ns", ns(s.time)}, {"by", robot(s.by)}, {"from", world::team_name(s.from)}});
  // The skill (or role) each robot executed, as segments of constant label.
  J skills = J::array();
  for (const auto& seg : segments_) {
    skills.push_back({{"robot", robot(seg.robot)},
                      {"label", seg.label},
                      {"start_ns", ns(seg.start)},
                      {"end_ns", ns(seg.end)}});
  }
  return J{{"kicks", kicks}, {"referee_calls", calls}, {"steals", steals}, {"executed", skills}};
}

}  // namespace skillscope::sim
