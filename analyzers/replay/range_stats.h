// The paper's Table 1, the SDA agreement and the match figures of one replayed log,
// counted from its events as the database's views count them (analyzers/store/schema.h),
// over the whole log or only the episodes and events that start inside a time range.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analyzers/match_analyzer.h"
#include "analyzers/replay/lanes.h"
#include "analyzers/store/stats_query.h"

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
// The stretches of a half ("first", "second", ...; see half_spans).
TimeRange half_range(const Lanes& lanes, const std::string& half);
TimeRange intersect(const TimeRange& a, const TimeRange& b);

enum class Table1Column {
  kUsesSuccess,
  kUsesTotal,
  kThreatPassSuccess,
  kThreatPassTotal,
  kThreatUnknown
};
inline constexpr int kTable1Columns = 5;
const char* table1_column_name(Table1Column c);

struct RangeStatsInput {
  const analyzers::AnalysisResult* result = nullptr;
  const Lanes* lanes = nullptr;  // possession spans and running play, for a range's seconds
  Timestamp origin;
  std::string yellow_name, blue_name;
};

// Yellow then blue, each with K, AnotD, DR, DM in that order (store::query_stats' shape).
// Without a range the possession and running seconds are the analysis' own (as stored);
// with one they are the possession lane's spans within running play and the range.
std::vector<analyzers::store::TeamStats> range_stats(const RangeStatsInput& in,
                                                     const std::optional<TimeRange>& range);

// The episodes (indices into result.episodes) a Table 1 cell counts, in time order.
std::vector<std::size_t> cell_episodes(const RangeStatsInput& in,
                                       const std::optional<TimeRange>& range, world::TeamColor team,
                                       const std::string& skill, Table1Column column);

}  // namespace skillscope::replay
