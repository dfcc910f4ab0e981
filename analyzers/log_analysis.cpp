#include "analyzers/log_analysis.h"

#include "analyzers/skill_replay.h"
#include "analyzers/store/content_hash.h"
#include "analyzers/threat_tracker.h"
#include "core/world/world_stream.h"

namespace skillscope::analyzers {

Result<LogAnalysis> analyze_log(const std::string& path, LogAnalysisOptions options) {
  LogAnalysis out;
  auto hash = store::content_hash(path);
  if (!hash) return hash.error();
  out.log.path = path;
  out.log.content_hash = hash.value();
  auto user_problem = options.world.on_problem;
  options.world.on_problem = [&](const Error& e) {
    out.problems.push_back(e);
    if (user_problem) user_problem(e);
  };
  auto stream = world::WorldStream::open(path, options.world);
  if (!stream) return stream.error();
  MatchAnalyzer analyzer(options.config, options.skills ? make_skill_evaluator(*options.skills) : EpisodeEvaluator{});
  std::optional<ThreatTracker> threats;
  if (options.skills) threats.emplace(*options.skills, options.frame_decisions);
  std::optional<Timestamp> first, last;
  while (auto f = stream->next()) {
    analyzer.on_frame(*f);
    if (threats && counts_as_play(*f, options.config)) threats->update(*f);
    if (options.on_frame) options.on_frame(*f);
    if (!first) first = f->time;
    last = f->time;
    if (f->referee.known) {
      out.log.yellow_team = f->referee.yellow.name;
      out.log.blue_team = f->referee.blue.name;
    }
  }
  analyzer.finish();
  out.result = analyzer.result();
  if (threats) {
    threats->finish();
    out.threats = std::move(threats->episodes());
    out.decisions = std::move(threats->decisions());
  }
  out.complete = stream->complete();
  out.log.duration_s = first ? (*last - *first).to_seconds() : 0.0;
  return out;
}

}  // namespace skillscope::analyzers
