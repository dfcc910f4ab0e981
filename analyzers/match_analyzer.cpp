#include "analyzers/match_analyzer.h"

#include <cmath>

namespace skillscope::analyzers {
namespace {
using world::Command;
bool is_restart(Command c) {
  switch (c) {
    case Command::kPrepareKickoffYellow:
    case Command::kPrepareKickoffBlue:
    case Command::kPreparePenaltyYellow:
    case Command::kPreparePenaltyBlue:
    case Command::kDirectFreeYellow:
    case Command::kDirectFreeBlue:
    case Command::kIndirectFreeYellow:
    case Command::kIndirectFreeBlue: return true;
    default: return false;
  }
}
// The robot whose dribbler the ball is on. Should two touch it (a stalemate), the one
// already holding it keeps it, else the closer.
std::optional<RobotId> on_dribbler(const world::WorldFrame& f, const ObservedSkillConfig& c,
                                   const std::optional<RobotId>& current) {
  if (!f.ball) return std::nullopt;
  std::optional<RobotId> best;
  double best_d = c.contact_distance;
  for (const auto& r : f.robots) {
    if (!ball_on_dribbler(r, f.ball->pos, c)) continue;
    const RobotId ref{r.team, r.id};
    if (current && *current == ref) return current;
    if (const double d = (f.ball->pos - r.pos).norm(); d <= best_d) {
      best = ref;
      best_d = d;
    }
  }
  return best;
}

// With nobody holding the ball: the robot going for it (A-not-D's approach), closest to a
// ball within approach_distance and slow relative to it; the one already holding an
// episode keeps it while it still qualifies.
std::optional<RobotId> approaching(const world::WorldFrame& f, const ObservedSkillConfig& c,
                                   const std::optional<RobotId>& current) {
  if (!f.ball) return std::nullopt;
  std::optional<RobotId> best;
  double best_d = c.approach_distance;
  for (const auto& r : f.robots) {
    const double d = (f.ball->pos - r.pos).norm();
    if (d > c.approach_distance || (f.ball->vel - r.vel).norm() >= c.approach_speed) continue;
    const RobotId ref{r.team, r.id};
    if (current && *current == ref) return current;
    if (d <= best_d) {
      best = ref;
      best_d = d;
    }
  }
  return best;
}

}  // namespace

MatchAnalyzer::MatchAnalyzer(const AnalyzerConfig& config, EpisodeEvaluator evaluator)
    : cfg_(config),
      possession_(config.possession),
      kicks_(config.kick),
      passes_(config.pass),
      episodes_(config.observed, std::move(evaluator)) {}

bool counts_as_play(const world::WorldFrame& f, const AnalyzerConfig& cfg) {
  return !cfg.only_running_play || !f.referee.known || f.referee.running;
}

void MatchAnalyzer::start_segment(const world::WorldFrame& f) {
  stop_play();
  possession_ = PossessionTracker(cfg_.possession);
  kicks_ = KickDetector(cfg_.kick);
  passes_ = PassTracker(cfg_.pass);
  sides_ = FieldSides();
  last_time_.reset();
  was_running_ = false;
  restart_pending_ = false;
  last_counter_.reset();
  segment_ = f.segment;
  ++result_.segments;
}

void MatchAnalyzer::on_frame(const world::WorldFrame& f) {
  // A new log segment: nothing before it can pair with what follows (a kick, a pass, a
  // possession span), and time-pruned state must restart. Smaller steps back in time stay
  // in the segment; the trackers' time windows absorb them.
  if (f.segment != segment_) start_segment(f);
  ++result_.frames;
  sides_.update(f);
  // A restart is pending from the command that calls it until its kick; the command
  // itself stays in force while play goes on, so only its change counts.
  if (f.referee.known && f.referee.command_counter != last_counter_) {
    last_counter_ = f.referee.command_counter;
    // NORMAL_START starts the prepared kick-off or penalty; anything else ends it.
    if (f.referee.command != world::Command::kNormalStart)
      restart_pending_ = is_restart(f.referee.command);
  }
  const bool running = counts_as_play(f, cfg_);
  const double dt = last_time_ ? (f.time - *last_time_).to_seconds() : 0.0;
  last_time_ = f.time;
  if (!running) {
    if (was_running_) {
      passes_.update(f);  // the stopping message may carry the goal event that confirms a goal
      stop_play();
    }
    was_running_ = false;
    return;
  }
  was_running_ = true;
  ++result_.running_frames;
  if (dt > 0 && dt < cfg_.max_frame_gap) {
    result_.running_s += dt;
    if (auto t = possession_.team())
      (*t == world::TeamColor::kYellow ? result_.yellow_possession_s : result_.blue_possession_s) +=
          dt;
  }

  recent_.push_back(f);
  while (recent_.size() > 1 &&
         f.time - recent_.front().time >
             Duration::seconds(cfg_.kick.speed_window + cfg_.kick.replay_margin)) {
    recent_.pop_front();
  }
  kicks_.update(f);
  bool fed = false;
  for (auto& k : kicks_.take_kicks()) {
    k.set_piece = k.set_piece || restart_pending_;
    restart_pending_ = false;
    result_.kicks.push_back(k);
    episodes_.on_kick(k);
    passes_.start(k, f, sides_);
    for (const auto& old : recent_) passes_.update(old);  // from the kick to now
    fed = true;
  }
  if (!fed) passes_.update(f);
  possession_.update(f, passes_.in_flight());
  // The robot with the ball on its dribbler holds it, even while the teams contest it;
  // otherwise the closest robot of the team in possession, if near enough; otherwise the
  // robot going for a slow ball (A-not-D).
  std::optional<RobotId> holder = on_dribbler(f, cfg_.observed, episodes_.current());
  if (auto team = possession_.team(); !holder && team && possession_.closest(*team).robot) {
    const auto& cl = possession_.closest(*team);
    const double hold =
        cfg_.possession.robot_radius + cfg_.possession.ball_radius + cfg_.possession.far_margin;
    if (cl.distance <= hold) holder = cl.robot;
  }
  if (!holder) holder = approaching(f, cfg_.observed, episodes_.current());
  episodes_.update(f, holder, restart_pending_);
  collect();
}

void MatchAnalyzer::collect() {
  for (auto& c : possession_.take_changes()) result_.possession_changes.push_back(c);
  for (auto& s : possession_.take_steals()) result_.steals.push_back(s);
  for (auto& p : passes_.take_passes()) {
    episodes_.on_pass(p, result_.passes.size());
    result_.passes.push_back(std::move(p));
  }
  for (auto& e : episodes_.take_done()) result_.episodes.push_back(std::move(e));
}

void MatchAnalyzer::stop_play() {
  kicks_.flush();
  for (auto& k : kicks_.take_kicks()) {
    result_.kicks.push_back(k);
    episodes_.on_kick(k);
  }
  passes_.flush();
  collect();
  episodes_.flush();
  collect();
  recent_.clear();
}

void MatchAnalyzer::finish() { stop_play(); }

}  // namespace skillscope::analyzers
