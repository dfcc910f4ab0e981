// What `skillscope report` shows of one match, gathered once: the match header, each
// team's Table 1 (analyzers::team_stats, the one implementation), the events behind the
// plots and lists, the ball's positions for the heat map, and optionally a variant
// comparison's tables. The HTML page (html_page.h) only prints this model.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/log_analysis.h"
#include "analyzers/report/table_format.h"
#include "analyzers/table1.h"
#include "core/log/log_summary.h"
#include "core/world/field_geometry.h"
#include "core/world/world_frame.h"

namespace skillscope::analyzers::html {

// The ball's position sampled every `step_s` seconds of receive time while a ball track
// exists: where a threat or a steal happened, for the heat map. Bounded by the log's
// length over the step (an hour at 0.1 s is 36,000 samples).
class BallTrack {
 public:
  explicit BallTrack(double step_s = 0.1) : step_ns_(static_cast<std::int64_t>(step_s * 1e9)) {}
  void on_frame(const world::WorldFrame& frame);
  // The sample nearest `t` within one step, or nullopt.
  std::optional<Eigen::Vector2d> at(Timestamp t) const;
  const world::FieldGeometry& field() const { return field_; }

 private:
  std::int64_t step_ns_;
  std::vector<std::pair<std::int64_t, Eigen::Vector2d>> samples_;  // by time
  world::FieldGeometry field_;
};

struct MatchHeader {
  std::string log_path;      // as given
  std::string log_name;      // the file name
  std::string content_hash;  // of the log's bytes, as the store names it
  std::string config_hash, tool_version;
  std::string yellow_name, blue_name;  // empty when the log names none
  std::optional<std::uint32_t> yellow_score, blue_score;
  std::vector<std::string> stages;
  double duration_s = 0;
  bool complete = true;  // false when the log ended in a fault
};

// A place on the field where something happened, s after the log's first record.
struct FieldEvent {
  double t_s = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

struct MatchReport {
  MatchHeader header;
  world::FieldGeometry field;
  Timestamp t0;  // the log's first record: every time in the report counts from it
  AnalysisResult result;
  std::vector<ThreatEpisode> threats;
  std::vector<TeamStats> teams;  // yellow, blue (named)
  std::vector<FieldEvent> threat_places, steal_places;
  std::vector<report::Table> comparison;  // with --variant: the compare summary and estimate
};

// The report of one analysed log. `summary` gives the score and stages; `track` the places.
MatchReport make_match_report(const LogAnalysis& analysis, const log::LogSummary& summary,
                              const BallTrack& track, const std::string& config_hash,
                              const std::string& tool_version);

// One log analysed for its report: analyze_log with a ball track fed from its frames, and
// the log's summary for the score and stages. The analysis is kept for a caller that
// stores it as a run. Fails only when the log cannot be opened (analyze_log's rule); the
// problems met are in `analysis.problems` and passed to options.world.on_problem.
struct AnalysedMatch {
  MatchReport report;
  LogAnalysis analysis;
};
Result<AnalysedMatch> analyse_match(const std::string& path, LogAnalysisOptions options,
                                    const std::string& config_hash,
                                    const std::string& tool_version);

// Seconds of `t` after the report's first record.
inline double seconds_in(const MatchReport& r, Timestamp t) { return (t - r.t0).to_seconds(); }

// One team over several matches: the Table 1 counts, agreement and figures summed (each
// match's from team_stats), by team name (colour when unnamed), in order of first appearance.
std::vector<TeamStats> tournament_teams(const std::vector<MatchReport>& matches);

}  // namespace skillscope::analyzers::html
