#include "analyzers/log_analysis.h"

#include <future>

#include "analyzers/skill_replay.h"
#include "analyzers/store/content_hash.h"
#include "analyzers/threat_tracker.h"
#include "core/world/world_stream.h"

namespace skillscope::analyzers {

struct FrameAnalyzer::State {
  explicit State(const LogAnalysisOptions& o)
      : config(o.config),
        analyzer(o.config, o.skills ? make_skill_evaluator(*o.skills) : EpisodeEvaluator{}) {
    if (o.skills) threats.emplace(*o.skills, o.frame_decisions);
  }
  AnalyzerConfig config;
  MatchAnalyzer analyzer;
  std::optional<ThreatTracker> threats;
  std::optional<Timestamp> first, last;
  std::string yellow_team, blue_team;
};

FrameAnalyzer::FrameAnalyzer(const LogAnalysisOptions& options)
    : s_(std::make_unique<State>(options)) {}
FrameAnalyzer::~FrameAnalyzer() = default;
FrameAnalyzer::FrameAnalyzer(FrameAnalyzer&&) noexcept = default;
FrameAnalyzer& FrameAnalyzer::operator=(FrameAnalyzer&&) noexcept = default;

void FrameAnalyzer::on_frame(const world::WorldFrame& f) {
  s_->analyzer.on_frame(f);
  if (s_->threats && counts_as_play(f, s_->config)) s_->threats->update(f);
  if (!s_->first) s_->first = f.time;
  s_->last = f.time;
  if (f.referee.known) {
    s_->yellow_team = f.referee.yellow.name;
    s_->blue_team = f.referee.blue.name;
  }
}

const AnalysisResult& FrameAnalyzer::partial() const { return s_->analyzer.result(); }

const std::vector<ThreatEpisode>& FrameAnalyzer::threats_so_far() const {
  static const std::vector<ThreatEpisode> kNone;
  return s_->threats ? s_->threats->episodes() : kNone;
}

void FrameAnalyzer::finish_state(State& s, LogAnalysis& out) {
  s.analyzer.finish();
  out.result = s.analyzer.result();
  if (s.threats) {
    s.threats->finish();
    out.threats = std::move(s.threats->episodes());
    out.decisions = std::move(s.threats->decisions());
  }
  out.log.yellow_team = s.yellow_team;
  out.log.blue_team = s.blue_team;
  out.log.duration_s = s.first ? (*s.last - *s.first).to_seconds() : 0.0;
}

void FrameAnalyzer::finish(LogAnalysis& out) { finish_state(*s_, out); }

void FrameAnalyzer::snapshot(LogAnalysis& out) const {
  State copy = *s_;
  finish_state(copy, out);
}

Result<std::string> log_content_hash(const std::string& path) { return store::content_hash(path); }

Result<std::string> log_content_hash(const std::string& path,
                                     const std::function<bool(std::uint64_t bytes)>& go_on) {
  return store::content_hash(path, go_on);
}

Result<LogAnalysis> analyze_log(const std::string& path, LogAnalysisOptions options) {
  LogAnalysis out;
  // The content hash reads the file once more: on a thread of its own, beside reading and
  // inflating the stream instead of before it. Its error still comes first.
  auto hashing = std::async(std::launch::async, [&path] { return store::content_hash(path); });
  auto user_problem = options.world.on_problem;
  options.world.on_problem = [&](const Error& e) {
    out.problems.push_back(e);
    if (user_problem) user_problem(e);
  };
  auto stream = world::WorldStream::open(path, options.world);
  if (!stream) {
    auto hash = hashing.get();
    if (!hash) return hash.error();
    return stream.error();
  }
  FrameAnalyzer analyzer(options);
  // One frame reused: its vectors and strings keep their storage from frame to frame.
  world::WorldFrame f;
  while (stream->next(f)) {
    analyzer.on_frame(f);
    if (options.on_frame) options.on_frame(f);
  }
  analyzer.finish(out);
  out.complete = stream->complete();
  auto hash = hashing.get();
  if (!hash) return hash.error();
  out.log.path = path;
  out.log.content_hash = hash.value();
  return out;
}

}  // namespace skillscope::analyzers
