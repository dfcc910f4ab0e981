#include "analyzers/replay/range_stats.h"

#include <algorithm>

#include "analyzers/replay/event_rows.h"

namespace skillscope::replay {
namespace {

bool in_range(const std::optional<TimeRange>& range, double t) {
  return !range || range->contains(t);
}

// A range's possession and running seconds: the possession lane's spans inside running
// play and the range.
void range_seconds(const Lanes& lanes, const TimeRange& range, world::TeamColor team,
                   analyzers::MatchFigures& f) {
  const TimeRange play = intersect(running_play(lanes), range);
  f.running_s = 0;
  for (const auto& [a, b] : play.spans) f.running_s += b - a;
  f.possession_s = 0;
  const Category mine = team == world::TeamColor::kYellow ? Category::kYellow : Category::kBlue;
  for (const Span& s : lanes.lane(LaneKind::kPossession).spans) {
    if (s.category == mine) f.possession_s += play.overlap(s.t0, s.t1);
  }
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

TimeRange half_range(const Lanes& lanes, world::Stage half) {
  TimeRange out;
  for (const HalfSpan& h : half_spans(lanes)) {
    if (h.stage == half) out.spans.emplace_back(h.t0, h.t1);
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

std::vector<std::size_t> cell_episodes(const RangeStatsInput& in,
                                       const std::optional<TimeRange>& range, world::TeamColor team,
                                       const std::string& skill, analyzers::Table1Column column) {
  std::vector<std::size_t> out;
  const auto& eps = in.result->episodes;
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const analyzers::PossessionEpisode& e = eps[i];
    if (e.robot.team != team || !analyzers::counts_in_table1(e) ||
        skill != analyzers::to_string(e.observed))
      continue;
    if (!in_range(range, (e.start - in.origin).to_seconds())) continue;
    if (analyzers::in_table1_cell(e, analyzers::pass_of(e, in.result->passes), column))
      out.push_back(i);
  }
  std::stable_sort(out.begin(), out.end(),
                   [&](std::size_t a, std::size_t b) { return eps[a].start < eps[b].start; });
  return out;
}

std::vector<analyzers::TeamStats> range_stats(const RangeStatsInput& in,
                                              const std::optional<TimeRange>& range) {
  analyzers::EventWindow window;
  if (range) {
    window = [&](Timestamp t) { return range->contains((t - in.origin).to_seconds()); };
  }
  std::vector<analyzers::TeamStats> out;
  for (world::TeamColor team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    analyzers::TeamStats ts = analyzers::team_stats(*in.result, team, window);
    ts.name = team == world::TeamColor::kYellow ? in.yellow_name : in.blue_name;
    if (range) range_seconds(*in.lanes, *range, team, ts.figures);
    out.push_back(std::move(ts));
  }
  return out;
}

}  // namespace skillscope::replay
