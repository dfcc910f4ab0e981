// The paper's Table 1, the SDA agreement and the match figures of one replayed log, over the
// whole log or only the episodes and events that start inside a time range: counted by
// analyzers::team_stats (analyzers/table1.h), as `skillscope stats` counts them.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analyzers/match_analyzer.h"
#include "analyzers/replay/lanes.h"
#include "analyzers/table1.h"

namespace skillscope::replay {

// A union of closed time spans, s since the first record.
struct TimeRange {
  std::vector<std::pair<double, double>> spans;
  bool contains(double t) const;
  // Seconds of [a, b] inside the range (spans may not overlap each other).
  double overlap(double a, double b) const;
};
TimeRange between(double t0, double t1);
TimeRange running_play(const Lanes& lanes);
// The stretches of a half: the referee lane's spans of that stage (see half_spans).
TimeRange half_range(const Lanes& lanes, world::Stage half);
TimeRange intersect(const TimeRange& a, const TimeRange& b);

struct RangeStatsInput {
  const analyzers::AnalysisResult* result = nullptr;
  const Lanes* lanes = nullptr;  // possession spans and running play, for a range's seconds
  Timestamp origin;
  std::string yellow_name, blue_name;
};

// Yellow then blue, each with K, AnotD, DR, DM in that order (store::query_stats' shape).
// Without a range the possession and running seconds are the analysis' own (as stored);
// with one they are the possession lane's spans within running play (Lanes::running, as
// analyzers::counts_as_play takes it) and the range.
std::vector<analyzers::TeamStats> range_stats(const RangeStatsInput& in,
                                              const std::optional<TimeRange>& range);

// The episodes (indices into result.episodes) a Table 1 cell counts, in time order.
std::vector<std::size_t> cell_episodes(const RangeStatsInput& in,
                                       const std::optional<TimeRange>& range, world::TeamColor team,
                                       const std::string& skill, analyzers::Table1Column column);

}  // namespace skillscope::replay
