#include "analyzers/replay/event_rows.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

namespace skillscope::replay {
namespace {

constexpr std::array<const char*, kRowKindCount> kKindNames = {
    "kick", "pass", "possession", "steal", "threat", "episode", "goal", "referee"};

std::string robot_text(const RobotId& r) {
  return std::string(team_name(r.team)) + " " + std::to_string(r.id);
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class RowMaker {
 public:
  RowMaker(Timestamp origin, std::vector<HalfSpan> halves)
      : origin_(origin), halves_(std::move(halves)) {}
  double rel(Timestamp t) const { return (t - origin_).to_seconds(); }
  EventRow& add(std::vector<EventRow>& rows, RowKind kind, double t, double t_end,
                std::size_t source) {
    EventRow& r = rows.emplace_back();
    r.kind = kind;
    r.t = t;
    r.t_end = t_end;
    r.source = source;
    r.half = half_at(halves_, t);
    return r;
  }

 private:
  Timestamp origin_;
  std::vector<HalfSpan> halves_;
};

void set_robot(EventRow& r, const RobotId& id) {
  r.team = id.team;
  r.robot = static_cast<int>(id.id);
}

}  // namespace

const char* row_kind_name(RowKind k) { return kKindNames[static_cast<std::size_t>(k)]; }

std::optional<RowKind> parse_row_kind(const std::string& name) {
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    if (name == kKindNames[i]) return static_cast<RowKind>(i);
  }
  return std::nullopt;
}

const char* half_name(world::Stage stage) {
  switch (stage) {
    case world::Stage::kNormalFirstHalf: return "first";
    case world::Stage::kNormalSecondHalf: return "second";
    case world::Stage::kExtraFirstHalf: return "extra_first";
    case world::Stage::kExtraSecondHalf: return "extra_second";
    case world::Stage::kPenaltyShootout: return "shootout";
    default: return "";
  }
}

std::vector<HalfSpan> half_spans(const Lanes& lanes) {
  std::vector<HalfSpan> out;
  for (const Span& s : lanes.lane(LaneKind::kReferee).spans) {
    if (!s.stage) continue;
    std::string half = half_name(*s.stage);
    if (!half.empty()) out.push_back(HalfSpan{s.t0, s.t1, *s.stage, std::move(half)});
  }
  return out;
}

std::string half_at(const std::vector<HalfSpan>& halves, double t) {
  for (const HalfSpan& h : halves) {
    if (t >= h.t0 && t <= h.t1) return h.name;
  }
  return "";
}

std::vector<EventRow> build_event_rows(const analyzers::AnalysisResult& r,
                                       const std::vector<analyzers::ThreatEpisode>& threats,
                                       const Lanes& lanes, Timestamp origin) {
  RowMaker m(origin, half_spans(lanes));
  std::vector<EventRow> rows;
  // The episode each pass's kick ended, for the kick's and pass's skill and threat columns,
  // and the pass each kick made.
  std::map<std::size_t, std::size_t> episode_of_pass;
  for (std::size_t i = 0; i < r.episodes.size(); ++i) {
    if (const auto& p = r.episodes[i].pass_index) episode_of_pass[*p] = i;
  }
  std::map<analyzers::KickKey, std::size_t> pass_of_kick;
  for (std::size_t i = 0; i < r.passes.size(); ++i)
    pass_of_kick[analyzers::kick_key(r.passes[i].kick)] = i;
  auto copy_episode = [&](EventRow& row, std::size_t pass) {
    auto it = episode_of_pass.find(pass);
    if (it == episode_of_pass.end()) return;
    const auto& e = r.episodes[it->second];
    row.skill = analyzers::to_string(e.observed);
    row.skill_confidence = e.confidence;
    row.sda_skill = e.sda_skill.value_or("");
    row.threat_at_start = e.threat_at_start;
    row.e = e.e_at_start;
  };
  for (std::size_t i = 0; i < r.passes.size(); ++i) {
    const auto& p = r.passes[i];
    EventRow& row = m.add(rows, RowKind::kPass, m.rel(p.kick.time), m.rel(p.end_time), i);
    set_robot(row, p.kick.kicker);
    row.outcome = analyzers::to_string(p.outcome);
    row.shot = p.shot;
    row.set_piece = p.kick.set_piece;
    copy_episode(row, i);
    row.detail = std::string(p.shot ? "shot" : "pass") + " by " + robot_text(p.kick.kicker) + ", " +
                 row.outcome + ", " + fixed(p.length) + " m" +
                 (p.receiver ? ", to " + robot_text(*p.receiver) : "");
    if (p.outcome == analyzers::PassOutcome::kGoal ||
        p.outcome == analyzers::PassOutcome::kOwnGoal) {
      const world::TeamColor kicker = p.kick.kicker.team;
      EventRow& g = m.add(rows, RowKind::kGoal, m.rel(p.end_time), m.rel(p.end_time), i);
      set_robot(g, p.kick.kicker);
      // The team credited: the kicker's, or the opponent for an own goal (match_figures).
      g.team = p.outcome == analyzers::PassOutcome::kGoal ? kicker : world::opponent(kicker);
      g.outcome = analyzers::to_string(p.outcome);
      g.detail =
          std::string(p.outcome == analyzers::PassOutcome::kGoal ? "goal by " : "own goal by ") +
          robot_text(p.kick.kicker);
    }
  }
  for (std::size_t i = 0; i < r.kicks.size(); ++i) {
    const auto& k = r.kicks[i];
    EventRow& row = m.add(rows, RowKind::kKick, m.rel(k.time), m.rel(k.time), i);
    set_robot(row, k.kicker);
    row.set_piece = k.set_piece;
    const auto pass = pass_of_kick.find(analyzers::kick_key(k));
    row.outcome = pass != pass_of_kick.end() ? "pass" : "kick";
    if (pass != pass_of_kick.end()) copy_episode(row, pass->second);
    row.detail = "kick by " + robot_text(k.kicker) + " at " + fixed(k.speed) + " m/s" +
                 (k.chip ? ", chip" : "");
  }
  for (std::size_t i = 0; i < r.possession_changes.size(); ++i) {
    const auto& c = r.possession_changes[i];
    EventRow& row = m.add(rows, RowKind::kPossession, m.rel(c.time), m.rel(c.time), i);
    row.team = c.to;
    if (c.robot) row.robot = static_cast<int>(c.robot->id);
    row.outcome = c.to ? team_name(*c.to) : "nobody";
    row.detail = std::string(c.from ? team_name(*c.from) : "nobody") + " to " + row.outcome;
  }
  for (std::size_t i = 0; i < r.steals.size(); ++i) {
    const auto& s = r.steals[i];
    EventRow& row = m.add(rows, RowKind::kSteal, m.rel(s.time), m.rel(s.time), i);
    set_robot(row, s.by);
    row.detail = "steal by " + robot_text(s.by) + " from " + team_name(s.from);
  }
  for (std::size_t i = 0; i < threats.size(); ++i) {
    const auto& th = threats[i];
    EventRow& row = m.add(rows, RowKind::kThreat, m.rel(th.start), m.rel(th.end), i);
    set_robot(row, th.carrier);
    row.detail =
        "threat on " + robot_text(th.carrier) + ", closest opponent " + fixed(th.min_d_t) + " m";
  }
  for (std::size_t i = 0; i < r.episodes.size(); ++i) {
    const auto& e = r.episodes[i];
    EventRow& row = m.add(rows, RowKind::kEpisode, m.rel(e.start), m.rel(e.end), i);
    set_robot(row, e.robot);
    row.outcome = analyzers::to_string(e.end_reason);
    row.skill = analyzers::to_string(e.observed);
    row.skill_confidence = e.confidence;
    row.sda_skill = e.sda_skill.value_or("");
    row.threat_at_start = e.threat_at_start;
    row.e = e.e_at_start;
    row.set_piece = e.set_piece;
    if (e.pass_index && *e.pass_index < r.passes.size()) row.shot = r.passes[*e.pass_index].shot;
    row.detail = robot_text(e.robot) + ": observed " + row.skill + " (confidence " +
                 fixed(e.confidence) + "), ended " + row.outcome +
                 (e.sda_skill ? "; SDA chose " + *e.sda_skill : "");
  }
  const auto& marks = lanes.lane(LaneKind::kReferee).marks;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    EventRow& row = m.add(rows, RowKind::kReferee, marks[i].t, marks[i].t, i);
    row.outcome = marks[i].label;
    row.detail = marks[i].detail;
  }
  std::stable_sort(rows.begin(), rows.end(), [](const EventRow& a, const EventRow& b) {
    return a.t != b.t ? a.t < b.t : a.kind < b.kind;
  });
  return rows;
}

}  // namespace skillscope::replay
