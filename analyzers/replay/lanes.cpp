#include "analyzers/replay/lanes.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace skillscope::replay {
namespace {

std::string robot_text(const analyzers::RobotRef& r) {
  return std::string(world::team_name(r.team)) + " " + std::to_string(r.id);
}

std::string fixed(double v, int decimals = 2) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

Category team_category(world::TeamColor c) {
  return c == world::TeamColor::kYellow ? Category::kYellow : Category::kBlue;
}

Category observed_category(analyzers::ObservedSkill s) {
  switch (s) {
    case analyzers::ObservedSkill::kKick: return Category::kSkillKick;
    case analyzers::ObservedSkill::kAlignNonDribbling: return Category::kSkillAlign;
    case analyzers::ObservedSkill::kDribblingRotate: return Category::kSkillRotate;
    case analyzers::ObservedSkill::kDribblingMove: return Category::kSkillMove;
    case analyzers::ObservedSkill::kNone: break;
  }
  return Category::kObservedNone;
}

bool is_half(world::Stage s) {
  using world::Stage;
  return s == Stage::kNormalFirstHalf || s == Stage::kNormalSecondHalf ||
         s == Stage::kExtraFirstHalf || s == Stage::kExtraSecondHalf ||
         s == Stage::kPenaltyShootout;
}

// Frames further apart than this are a gap in the vision stream.
constexpr double kCameraGapS = 0.2;
// A ball missed for a frame or two is camera noise; the lane shows longer losses.
constexpr double kBallUnseenMinS = 0.05;

void close_into(std::optional<Span>& open, Lane& lane, double t1) {
  if (!open) return;
  open->t1 = t1;
  lane.spans.push_back(std::move(*open));
  open.reset();
}

bool matches(EventKind kind, Category c) {
  switch (kind) {
    case EventKind::kKick: return c >= Category::kPassCompleted && c <= Category::kKick;
    case EventKind::kPassCompleted: return c == Category::kPassCompleted;
    case EventKind::kPassIntercepted: return c == Category::kPassIntercepted;
    case EventKind::kPassFailed:
      return c == Category::kPassIntercepted || c == Category::kPassOut ||
             c == Category::kShotMissed || c == Category::kPassOther;
    case EventKind::kGoal: return c == Category::kGoal;
    case EventKind::kRefereeCommand: return c == Category::kCommand;
    case EventKind::kSkillChange: return false;
  }
  return false;
}

}  // namespace

Lanes::Lanes() {
  for (LaneKind k : kLanes) lanes[k].kind = k;
}

const char* lane_name(LaneKind k) {
  switch (k) {
    case LaneKind::kPossession: return "Possession";
    case LaneKind::kSdaYellow: return "SDA yellow";
    case LaneKind::kSdaBlue: return "SDA blue";
    case LaneKind::kEpisodes: return "Observed skill";
    case LaneKind::kThreats: return "Threats";
    case LaneKind::kKicks: return "Kicks, passes";
    case LaneKind::kReferee: return "Referee";
    case LaneKind::kDataQuality: return "Data quality";
    case LaneKind::kVariantA: return "Variant A";
    case LaneKind::kVariantB: return "Variant B";
    case LaneKind::kDivergence: return "A != B";
  }
  return "?";
}

const char* event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::kKick: return "kick";
    case EventKind::kPassCompleted: return "completed pass";
    case EventKind::kPassIntercepted: return "intercepted pass";
    case EventKind::kPassFailed: return "failed pass";
    case EventKind::kGoal: return "goal";
    case EventKind::kRefereeCommand: return "referee command";
    case EventKind::kSkillChange: return "skill change";
  }
  return "?";
}

Category pass_category(const analyzers::PassEvent& p) {
  using analyzers::PassOutcome;
  switch (p.outcome) {
    case PassOutcome::kCompleted: return Category::kPassCompleted;
    case PassOutcome::kIntercepted: return Category::kPassIntercepted;
    case PassOutcome::kOutTouchLine:
    case PassOutcome::kOutGoalLine: return Category::kPassOut;
    case PassOutcome::kGoal:
    case PassOutcome::kOwnGoal: return Category::kGoal;
    case PassOutcome::kShotMissed: return Category::kShotMissed;
    case PassOutcome::kOther: break;
  }
  return Category::kPassOther;
}

Category skill_category(skills::Skill s) {
  switch (s) {
    case skills::Skill::kKick: return Category::kSkillKick;
    case skills::Skill::kAlignNonDribbling: return Category::kSkillAlign;
    case skills::Skill::kDribbleRotate: return Category::kSkillRotate;
    case skills::Skill::kDribbleMove: return Category::kSkillMove;
  }
  return Category::kSkillAlign;
}

void LaneBuilder::add_frame(const world::WorldFrame& f) {
  const double t = rel(f.time);
  Lane& referee = lanes_[LaneKind::kReferee];
  Lane& quality = lanes_[LaneKind::kDataQuality];
  std::optional<Span>& stage = open_[LaneKind::kReferee];
  std::optional<Span>& unseen_span = open_[LaneKind::kDataQuality];
  if (last_frame_t_ && t - *last_frame_t_ > kCameraGapS) {
    quality.spans.push_back(Span{*last_frame_t_, t, Category::kCameraGap, "gap",
                                 "no vision for " + fixed(t - *last_frame_t_) + " s"});
  }
  const bool unseen = !f.ball || !f.ball->seen;
  if (unseen && !unseen_span) unseen_span = Span{t, t, Category::kBallUnseen, "", "ball not seen"};
  if (!unseen && unseen_span) {
    if (t - unseen_span->t0 >= kBallUnseenMinS) {
      unseen_span->detail = "ball not seen for " + fixed(t - unseen_span->t0) + " s";
      close_into(unseen_span, quality, t);
    }
    unseen_span.reset();
  }
  if (f.referee.known) {
    if (stage && stage->stage != f.referee.stage) close_into(stage, referee, t);
    if (!stage) {
      const std::string name = world::stage_name(f.referee.stage);
      stage = Span{t,
                   t,
                   is_half(f.referee.stage) ? Category::kStageRunning : Category::kStageBreak,
                   name,
                   "stage " + name,
                   f.referee.stage};
    }
    // A new command, or the same one given again (the counter moves on).
    if (!last_command_ || last_command_->first != f.referee.command ||
        last_command_->second != f.referee.command_counter) {
      const std::string cmd = world::command_name(f.referee.command);
      referee.marks.push_back(Mark{t, Category::kCommand, cmd,
                                   cmd + (f.referee.running ? " (ball in play)" : " (stopped)")});
      last_command_ = {f.referee.command, f.referee.command_counter};
    }
  }
  // The analyzers' own test, with their config: only_running_play off counts every frame.
  const bool running = analyzers::counts_as_play(f, config_);
  if (running && !open_running_) open_running_ = t;
  if (!running && open_running_) {
    running_.emplace_back(*open_running_, t);
    open_running_.reset();
  }
  last_frame_t_ = t;
  last_t_ = std::max(last_t_, t);
}

void LaneBuilder::add_decision(const skills::DecisionRow& row) {
  const LaneKind k =
      row.team == world::TeamColor::kYellow ? LaneKind::kSdaYellow : LaneKind::kSdaBlue;
  const Category c = skill_category(row.decision.skill);
  const double t = rel(row.time);
  auto& open = open_[k];
  auto& last_frame = last_decision_frame_[k];
  const bool consecutive = last_frame && *last_frame + 1 == row.frame_index;
  const std::string label =
      std::string(skills::skill_name(row.decision.skill)) + " " + std::to_string(row.robot);
  if (open && (!consecutive || open->label != label))
    close_into(open, lanes_[k], consecutive ? t : open->t1);
  if (!open) {
    open = Span{t, t, c, label,
                std::string(world::team_name(row.team)) + " " + std::to_string(row.robot) + ": " +
                    skills::skill_name(row.decision.skill) + ", " +
                    skills::sda_branch_reason(row.decision.branch)};
  }
  open->t1 = t;
  last_frame = row.frame_index;
}

void LaneBuilder::set_events(const analyzers::AnalysisResult& r,
                             const std::vector<analyzers::ThreatEpisode>& threats) {
  Lane possession, episodes, threat_lane, kicks;
  for (std::size_t i = 0; i < r.possession_changes.size(); ++i) {
    const auto& c = r.possession_changes[i];
    const double t0 = rel(c.time);
    const double t1 =
        i + 1 < r.possession_changes.size() ? rel(r.possession_changes[i + 1].time) : last_t_;
    if (!c.to) continue;
    possession.spans.push_back(
        Span{t0, t1, team_category(*c.to), world::team_name(*c.to),
             std::string(world::team_name(*c.to)) + " in possession" +
                 (c.robot ? " (robot " + std::to_string(c.robot->id) + ")" : "")});
  }
  for (const auto& e : r.episodes) {
    std::string detail = robot_text(e.robot) + ": observed " + analyzers::to_string(e.observed) +
                         ", ended " + analyzers::to_string(e.end_reason);
    if (e.sda_skill) detail += "; SDA chose " + *e.sda_skill;
    if (e.threat_at_start)
      detail += *e.threat_at_start ? "; threat at start" : "; no threat at start";
    episodes.spans.push_back(Span{
        rel(e.start), rel(e.end), observed_category(e.observed),
        std::string(analyzers::to_string(e.observed)) + " " + std::to_string(e.robot.id), detail});
  }
  for (const auto& th : threats) {
    threat_lane.spans.push_back(Span{
        rel(th.start), rel(th.end), Category::kThreat, std::to_string(th.carrier.id),
        "threat on " + robot_text(th.carrier) + ", closest opponent " + fixed(th.min_d_t) + " m"});
  }
  std::set<analyzers::KickKey> pass_kicks;
  for (const auto& p : r.passes) {
    pass_kicks.insert(analyzers::kick_key(p.kick));
    std::string detail = std::string(p.shot ? "shot" : "pass") + " by " +
                         robot_text(p.kick.kicker) + ", " + analyzers::to_string(p.outcome) + ", " +
                         fixed(p.length) + " m at " + fixed(p.kick.speed) + " m/s";
    if (p.receiver) detail += ", to " + robot_text(*p.receiver);
    kicks.marks.push_back(
        Mark{rel(p.kick.time), pass_category(p), analyzers::to_string(p.outcome), detail});
  }
  for (const auto& k : r.kicks) {
    if (pass_kicks.count(analyzers::kick_key(k))) continue;  // marked as its pass
    kicks.marks.push_back(
        Mark{rel(k.time), Category::kKick, "kick",
             "kick by " + robot_text(k.kicker) + " at " + fixed(k.speed) + " m/s"});
  }
  auto by_t0 = [](const Span& a, const Span& b) { return a.t0 < b.t0; };
  auto by_t = [](const Mark& a, const Mark& b) { return a.t < b.t; };
  std::stable_sort(episodes.spans.begin(), episodes.spans.end(), by_t0);
  std::stable_sort(threat_lane.spans.begin(), threat_lane.spans.end(), by_t0);
  std::stable_sort(kicks.marks.begin(), kicks.marks.end(), by_t);
  lanes_[LaneKind::kPossession] = std::move(possession);
  lanes_[LaneKind::kEpisodes] = std::move(episodes);
  lanes_[LaneKind::kThreats] = std::move(threat_lane);
  lanes_[LaneKind::kKicks] = std::move(kicks);
}

Lanes LaneBuilder::snapshot() const {
  Lanes out;
  out.end_s = last_t_;
  out.running = running_;
  if (open_running_) out.running.emplace_back(*open_running_, last_t_);
  for (LaneKind k : kLanes) {
    Lane& l = out.lane(k);
    l.spans = lanes_[k].spans;
    l.marks = lanes_[k].marks;
    if (const auto& open = open_[k]) {
      // An SDA span ends at its last decision; the others reach the last frame.
      Span s = *open;
      if (k != LaneKind::kSdaYellow && k != LaneKind::kSdaBlue) s.t1 = last_t_;
      l.spans.push_back(std::move(s));
    }
  }
  return out;
}

std::optional<double> next_event(const Lanes& lanes, EventKind kind, double t, bool forward) {
  constexpr double kEps = 1e-6;
  std::vector<double> times;
  if (kind == EventKind::kSkillChange) {
    for (LaneKind k : {LaneKind::kSdaYellow, LaneKind::kSdaBlue}) {
      const Lane& l = lanes.lane(k);
      for (std::size_t i = 1; i < l.spans.size(); ++i) {
        if (l.spans[i].category != l.spans[i - 1].category) times.push_back(l.spans[i].t0);
      }
    }
  } else {
    for (LaneKind k : {LaneKind::kKicks, LaneKind::kReferee}) {
      for (const Mark& m : lanes.lane(k).marks) {
        if (matches(kind, m.category)) times.push_back(m.t);
      }
    }
  }
  std::optional<double> best;
  for (double v : times) {
    if (forward && v > t + kEps && (!best || v < *best)) best = v;
    if (!forward && v < t - kEps && (!best || v > *best)) best = v;
  }
  return best;
}

}  // namespace skillscope::replay
