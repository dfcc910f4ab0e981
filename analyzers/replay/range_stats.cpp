#include "analyzers/replay/range_stats.h"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>

#include "analyzers/replay/event_rows.h"

namespace skillscope::replay {
namespace {

constexpr std::array<const char*, 4> kSkills = {"K", "AnotD", "DR", "DM"};
using analyzers::PassEvent;
using analyzers::PassOutcome;
using analyzers::PossessionEpisode;

using KickKey = std::tuple<std::int64_t, int, int>;
KickKey key_of(const analyzers::KickEvent& k) {
  return {k.time.ns(), static_cast<int>(k.kicker.team), static_cast<int>(k.kicker.id)};
}

// The stored pass an episode links to (the passes table row its pass_id names).
class PassIndex {
 public:
  explicit PassIndex(const std::vector<PassEvent>& passes) {
    for (const PassEvent& p : passes) by_kick_.emplace(key_of(p.kick), &p);
  }
  const PassEvent* of(const PossessionEpisode& e) const {
    if (!e.pass) return nullptr;
    auto it = by_kick_.find(key_of(e.pass->kick));
    return it == by_kick_.end() ? nullptr : it->second;
  }

 private:
  std::map<KickKey, const PassEvent*> by_kick_;
};

bool in_range(const std::optional<TimeRange>& range, double t) {
  return !range || range->contains(t);
}

// The table1 view's row filter and its columns, for one episode.
bool counts(const PossessionEpisode& e) {
  return !e.set_piece && e.observed != analyzers::ObservedSkill::kNone;
}

bool in_cell(const PossessionEpisode& e, const PassEvent* p, Table1Column c) {
  const bool threat_pass = e.threat_at_start.value_or(false) && p && !p->shot;
  switch (c) {
    case Table1Column::kUsesSuccess: return e.end_reason == analyzers::EpisodeEnd::kKicked;
    case Table1Column::kUsesTotal: return true;
    case Table1Column::kThreatPassSuccess:
      return threat_pass && p->outcome == PassOutcome::kCompleted;
    case Table1Column::kThreatPassTotal: return threat_pass;
    case Table1Column::kThreatUnknown: return !e.threat_at_start.has_value();
  }
  return false;
}

analyzers::store::MatchFigures figures(const RangeStatsInput& in,
                                       const std::optional<TimeRange>& range,
                                       world::TeamColor team) {
  analyzers::store::MatchFigures f;
  auto rel = [&](Timestamp t) { return (t - in.origin).to_seconds(); };
  for (const PassEvent& p : in.result->passes) {
    if (!in_range(range, rel(p.kick.time))) continue;
    const bool own = p.kick.kicker.team == team;
    if (own && !p.shot) ++f.passes;
    if (own && !p.shot && p.outcome == PassOutcome::kCompleted) ++f.passes_completed;
    if (!own && p.receiver && p.receiver->team == team && p.outcome == PassOutcome::kIntercepted) {
      ++f.interceptions;
    }
    if (own && p.shot) ++f.shots;
    if ((own && p.outcome == PassOutcome::kGoal) || (!own && p.outcome == PassOutcome::kOwnGoal))
      ++f.goals;
  }
  for (const auto& s : in.result->steals) {
    if (s.by.team == team && in_range(range, rel(s.time))) ++f.steals;
  }
  if (!range) {
    f.running_s = in.result->running_s;
    f.possession_s = team == world::TeamColor::kYellow ? in.result->yellow_possession_s
                                                       : in.result->blue_possession_s;
    return f;
  }
  const TimeRange play = intersect(running_play(*in.lanes), *range);
  for (const auto& [a, b] : play.spans) f.running_s += b - a;
  const Category mine = team == world::TeamColor::kYellow ? Category::kYellow : Category::kBlue;
  for (const Span& s : in.lanes->lane(LaneKind::kPossession).spans) {
    if (s.category == mine) f.possession_s += play.overlap(s.t0, s.t1);
  }
  return f;
}

}  // namespace

bool TimeRange::contains(double t) const {
  return std::any_of(spans.begin(), spans.end(),
                     [t](const auto& s) { return t >= s.first && t <= s.second; });
}

double TimeRange::overlap(double a, double b) const {
  double sum = 0;
  for (const auto& [s0, s1] : spans) sum += std::max(0.0, std::min(b, s1) - std::max(a, s0));
  return sum;
}

TimeRange between(double t0, double t1) {
  return TimeRange{{{std::min(t0, t1), std::max(t0, t1)}}};
}

TimeRange running_play(const Lanes& lanes) { return TimeRange{lanes.running}; }

TimeRange half_range(const Lanes& lanes, const std::string& half) {
  TimeRange out;
  for (const HalfSpan& h : half_spans(lanes)) {
    if (h.name == half) out.spans.emplace_back(h.t0, h.t1);
  }
  return out;
}

TimeRange intersect(const TimeRange& a, const TimeRange& b) {
  TimeRange out;
  for (const auto& [a0, a1] : a.spans) {
    for (const auto& [b0, b1] : b.spans) {
      const double lo = std::max(a0, b0), hi = std::min(a1, b1);
      if (lo <= hi) out.spans.emplace_back(lo, hi);
    }
  }
  std::sort(out.spans.begin(), out.spans.end());
  return out;
}

const char* table1_column_name(Table1Column c) {
  switch (c) {
    case Table1Column::kUsesSuccess: return "uses kicked";
    case Table1Column::kUsesTotal: return "uses";
    case Table1Column::kThreatPassSuccess: return "threat passes completed";
    case Table1Column::kThreatPassTotal: return "threat passes";
    case Table1Column::kThreatUnknown: return "threat unknown";
  }
  return "?";
}

std::vector<std::size_t> cell_episodes(const RangeStatsInput& in,
                                       const std::optional<TimeRange>& range, world::TeamColor team,
                                       const std::string& skill, Table1Column column) {
  const PassIndex passes(in.result->passes);
  std::vector<std::size_t> out;
  const auto& eps = in.result->episodes;
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const PossessionEpisode& e = eps[i];
    if (e.robot.team != team || !counts(e) || skill != analyzers::to_string(e.observed)) continue;
    if (!in_range(range, (e.start - in.origin).to_seconds())) continue;
    if (in_cell(e, passes.of(e), column)) out.push_back(i);
  }
  std::stable_sort(out.begin(), out.end(),
                   [&](std::size_t a, std::size_t b) { return eps[a].start < eps[b].start; });
  return out;
}

std::vector<analyzers::store::TeamStats> range_stats(const RangeStatsInput& in,
                                                     const std::optional<TimeRange>& range) {
  const PassIndex passes(in.result->passes);
  std::vector<analyzers::store::TeamStats> out;
  for (world::TeamColor team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    analyzers::store::TeamStats ts;
    ts.color = team_name(team);
    ts.name = team == world::TeamColor::kYellow ? in.yellow_name : in.blue_name;
    for (const char* sk : kSkills) ts.skills.push_back(analyzers::store::SkillStats{sk});
    analyzers::store::Agreement agreement;
    bool any_sda = false;
    for (const PossessionEpisode& e : in.result->episodes) {
      if (e.robot.team != team || !counts(e) ||
          !in_range(range, (e.start - in.origin).to_seconds()))
        continue;
      const std::string observed = analyzers::to_string(e.observed);
      auto& s = *std::find_if(ts.skills.begin(), ts.skills.end(),
                              [&](const auto& x) { return x.skill == observed; });
      const PassEvent* p = passes.of(e);
      s.uses_success += in_cell(e, p, Table1Column::kUsesSuccess);
      s.uses_total += 1;
      s.threat_pass_success += in_cell(e, p, Table1Column::kThreatPassSuccess);
      s.threat_pass_total += in_cell(e, p, Table1Column::kThreatPassTotal);
      s.threat_unknown += in_cell(e, p, Table1Column::kThreatUnknown);
      if (!e.sda_skill) continue;
      any_sda = true;
      const bool kicked = e.end_reason == analyzers::EpisodeEnd::kKicked;
      if (*e.sda_skill == observed) {
        ++agreement.agree_total;
        agreement.agree_success += kicked;
      } else {
        ++agreement.differ_total;
        agreement.differ_success += kicked;
      }
    }
    if (any_sda) ts.agreement = agreement;
    ts.figures = figures(in, range, team);
    out.push_back(std::move(ts));
  }
  return out;
}

}  // namespace skillscope::replay
