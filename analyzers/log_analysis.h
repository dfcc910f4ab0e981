// One log from file to analysis result: the world stream, every analyzer, the log's facts.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/match_analyzer.h"
#include "analyzers/store/run_writer.h"
#include "core/skills/skills_config.h"
#include "core/common/result.h"
#include "core/world/world_options.h"

namespace skillscope::analyzers {

struct LogAnalysisOptions {
  AnalyzerConfig config = default_analyzer_config();
  world::WorldOptions world;
  // With the skills engine's config: the threat and SDA replay on every episode, and
  // threat episodes of every carrier; without it those columns stay empty.
  std::optional<skills::SkillsConfig> skills;
  bool frame_decisions = false;  // also the SDA decision on every carrier frame
  // Called on every frame after the analyzers saw it (per-frame decisions, progress).
  std::function<void(const world::WorldFrame&)> on_frame;
};

struct LogAnalysis {
  store::LogRecord log;
  AnalysisResult result;
  std::vector<ThreatEpisode> threats;
  std::vector<store::FrameDecisionRow> decisions;
  bool complete = true;         // false when the log ended in a fault
  std::vector<Error> problems;  // everything reported while reading
};

// Every analyzer of analyze_log over frames fed one at a time: analyze_log drives it from
// a file, the replay from the frames it indexes.
class FrameAnalyzer {
 public:
  explicit FrameAnalyzer(const LogAnalysisOptions& options);
  ~FrameAnalyzer();
  FrameAnalyzer(FrameAnalyzer&&) noexcept;
  FrameAnalyzer& operator=(FrameAnalyzer&&) noexcept;

  void on_frame(const world::WorldFrame& frame);
  // Events found so far (passes and episodes still open are not in it yet).
  const AnalysisResult& partial() const;
  const std::vector<ThreatEpisode>& threats_so_far() const;
  // Ends open passes, episodes and threats and moves every result into `out` (result,
  // threats, decisions, team names, duration). Call once, after the last frame.
  void finish(LogAnalysis& out);
  // What finish() would give if the frames ended here, leaving this analyzer running (a
  // copy of its state is finished): a live run stored at half-time.
  void snapshot(LogAnalysis& out) const;

 private:
  struct State;
  static void finish_state(State& s, LogAnalysis& out);
  std::unique_ptr<State> s_;
};

// The content hash a stored run names its log by (XXH3-64 of the bytes, hex): a renamed
// log keeps it. For front ends that key their own files by it (bookmarks).
Result<std::string> log_content_hash(const std::string& path);
// The same, calling `go_on` with the bytes hashed so far after every megabyte (from the
// calling thread); when it returns false the hash stops with an error saying so.
Result<std::string> log_content_hash(const std::string& path,
                                     const std::function<bool(std::uint64_t bytes)>& go_on);

// Fails only when the log cannot be opened or hashed; problems met while reading are
// kept in `problems` and the analysis covers what was read.
Result<LogAnalysis> analyze_log(const std::string& path, LogAnalysisOptions options);

}  // namespace skillscope::analyzers
