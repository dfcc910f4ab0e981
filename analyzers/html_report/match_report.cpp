#include "analyzers/html_report/match_report.h"

#include <algorithm>
#include <filesystem>

namespace skillscope::analyzers::html {

void BallTrack::on_frame(const world::WorldFrame& frame) {
  field_ = frame.field;
  if (!frame.ball) return;
  const std::int64_t t = frame.time.ns();
  // A later segment whose clock jumps back adds nothing until it passes the last sample:
  // the track stays ordered by time.
  if (!samples_.empty() && t < samples_.back().first + step_ns_) return;
  samples_.emplace_back(t, frame.ball->pos);
}

std::optional<Eigen::Vector2d> BallTrack::at(Timestamp t) const {
  const auto it = std::lower_bound(samples_.begin(), samples_.end(), t.ns(),
                                   [](const auto& s, std::int64_t v) { return s.first < v; });
  const auto near = [&](auto i) { return std::llabs(i->first - t.ns()) <= step_ns_; };
  if (it != samples_.end() && near(it)) return it->second;
  if (it != samples_.begin() && near(std::prev(it))) return std::prev(it)->second;
  return std::nullopt;
}

MatchReport make_match_report(const LogAnalysis& analysis, const log::LogSummary& summary,
                              const BallTrack& track, const std::string& config_hash,
                              const std::string& tool_version) {
  MatchReport r;
  MatchHeader& h = r.header;
  h.log_path = analysis.log.path;
  h.log_name = std::filesystem::path(analysis.log.path).filename().string();
  h.content_hash = analysis.log.content_hash;
  h.config_hash = config_hash;
  h.tool_version = tool_version;
  h.yellow_name = analysis.log.yellow_team;
  h.blue_name = analysis.log.blue_team;
  h.yellow_score = summary.yellow_score;
  h.blue_score = summary.blue_score;
  h.stages = summary.stages;
  h.duration_s = analysis.log.duration_s;
  h.complete = analysis.complete;
  r.field = track.field();
  r.t0 = summary.first.value_or(Timestamp());
  r.result = analysis.result;
  r.threats = analysis.threats;
  for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
    TeamStats ts = team_stats(r.result, team);
    ts.name = team == world::TeamColor::kYellow ? h.yellow_name : h.blue_name;
    r.teams.push_back(std::move(ts));
  }
  for (const ThreatEpisode& t : r.threats)
    if (auto p = track.at(t.start)) r.threat_places.push_back({seconds_in(r, t.start), *p});
  for (const StealEvent& s : r.result.steals)
    if (auto p = track.at(s.time)) r.steal_places.push_back({seconds_in(r, s.time), *p});
  return r;
}

Result<AnalysedMatch> analyse_match(const std::string& path, LogAnalysisOptions options,
                                    const std::string& config_hash,
                                    const std::string& tool_version) {
  BallTrack track;
  auto chained = options.on_frame;
  options.on_frame = [&track, chained](const world::WorldFrame& f) {
    track.on_frame(f);
    if (chained) chained(f);
  };
  auto analysis = analyze_log(path, std::move(options));
  if (!analysis) return analysis.error();
  // The second read only counts records (no fusion); its problems were reported by the first.
  auto summary = log::summarize_log(path);
  if (!summary) return summary.error();
  AnalysedMatch out;
  out.report = make_match_report(*analysis, *summary, track, config_hash, tool_version);
  out.analysis = std::move(analysis.value());
  return out;
}

std::vector<TeamStats> tournament_teams(const std::vector<MatchReport>& matches) {
  std::vector<TeamStats> out;
  for (const MatchReport& m : matches) {
    for (const TeamStats& t : m.teams) {
      const std::string key = t.name.empty() ? t.color : t.name;
      auto at = std::find_if(out.begin(), out.end(), [&](const TeamStats& o) {
        return (o.name.empty() ? o.color : o.name) == key;
      });
      if (at == out.end()) {
        out.push_back(t);
      } else {
        add_team_stats(*at, t);
        if (at->color != t.color) at->color = "both colours";
      }
    }
  }
  return out;
}

}  // namespace skillscope::analyzers::html
