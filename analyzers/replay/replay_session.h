// A log opened for replay: one pass indexes every frame into a frame cache while the
// analyzers and the SDA run beside it on worker threads; every accessor is safe to call
// from the GUI thread while they work. The Qt-free engine behind skillscope-gui.
//
// Threads: the session owns its workers (the indexer, the decider and, with a database,
// the lookup that hashes the log) and joins them when destroyed. Whatever else reads it
// from a thread of its own (a VariantRun) holds it by shared_ptr, so it cannot go away
// underneath. Every wait is on a condition variable and ends on stop() or a stop token.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "analyzers/analyzer_config.h"
#include "analyzers/log_analysis.h"
#include "analyzers/replay/lanes.h"
#include "core/common/result.h"
#include "core/skills/decision_run.h"
#include "core/skills/skills_config.h"
#include "core/world/world_frame.h"
#include "core/world/world_options.h"

namespace skillscope::replay {

struct ReplayOptions {
  world::WorldOptions world;  // its on_problem is called from the indexing thread
  analyzers::AnalyzerConfig analyzers = analyzers::default_analyzer_config();
  skills::SkillsConfig skills;
  bool analysis = true;   // run the analyzers (events, episodes, threats)
  bool decisions = true;  // run the SDA on every carrier frame
  unsigned decision_jobs = 2;
  // Added to the workers' nice value (Linux: per thread), so that a GUI thread is served
  // first on a machine the workers keep busy. 0 leaves them as they are.
  int worker_nice = 0;
  std::string config_hash;  // of the config the options came from
  // An analysis database (`analyze --db`): the events of this log's run with config_hash
  // are read from it instead of running the analyzers; without such a run they run.
  std::string database;
};

// Frames from somewhere other than a log file, such as the league's network feeds as they
// arrive: the indexer takes them in order, as it takes a log's.
class FrameFeed {
 public:
  virtual ~FrameFeed() = default;
  // Blocks until the next frame (true) or the end of the feed (false). Called by the
  // indexer's thread only.
  virtual bool next(world::WorldFrame& out) = 0;
  // Makes a next() in progress, and every later one, return false soon. Any thread.
  virtual void stop() = 0;
  // Receive time of the feed's first record (t = 0); nullopt: the first frame's time.
  virtual std::optional<Timestamp> first_record_time() const = 0;
  // False once the feed ended in a fault.
  virtual bool complete() const { return true; }
};

struct ReplayProgress {
  double fraction = 0;  // of the file read
  std::uint64_t frames = 0;
  bool frames_done = false, analysis_done = false, decisions_done = false;
  // With a database: its lookup (hashing the log to find its run) is still running, and
  // the fraction of the file hashed. Frames are read meanwhile.
  bool looking_up = false;
  double lookup_fraction = 0;
  bool live = false;  // frames come from a FrameFeed: fraction means nothing, no end yet
  bool all_done() const { return frames_done && analysis_done && decisions_done; }
};

class ReplaySession {
 public:
  // Opens the log and checks its header; fails on a missing, empty or foreign file.
  // Nothing runs until start().
  static Result<std::unique_ptr<ReplaySession>> open(const std::string& path,
                                                     ReplayOptions options);
  // The same over frames of a feed (live): `name` stands for the log's path (the recorded
  // log's, or a name of the feeds). options.world is not used (the feed builds its frames);
  // options.database neither (a feed has no stored run). The session shares the feed and
  // stops it on stop().
  static std::unique_ptr<ReplaySession> open_feed(std::string name, std::shared_ptr<FrameFeed> feed,
                                                  ReplayOptions options);
  ~ReplaySession();  // stops the workers and waits for them
  ReplaySession(const ReplaySession&) = delete;
  ReplaySession& operator=(const ReplaySession&) = delete;

  void start();
  // Blocks until every worker has finished (tests, benchmarks, --screenshot).
  void wait();
  // Asks every worker to stop soon (between two frames) and wakes every wait below; what
  // was read stays readable. The destructor calls it.
  void stop();
  // Blocks until frame 0 exists or indexing ended, stop() was called or `stop` requested;
  // true when frame 0 exists, false when it does not or on a stop (a stopped reader reads
  // nothing more).
  bool wait_first_frame(std::stop_token stop = {}) const;
  // The same for frame i: woken as frames arrive (in batches) and when indexing ends.
  bool wait_frame(std::size_t i, std::stop_token stop = {}) const;
  // Blocks until the SDA worker has been over every frame (true), or a stop as above.
  bool wait_decisions(std::stop_token stop = {}) const;

  const std::string& path() const;
  std::size_t frame_count() const;
  // Frame i exactly as a linear pass of the world stream gives it; false past the end.
  bool frame(std::size_t i, world::WorldFrame& out) const;
  // Seconds since the log's first record (the CLI's --from / --to clock).
  double t_rel(std::size_t i) const;
  // The first record's time (t = 0), once the first frame exists.
  std::optional<Timestamp> origin() const;
  // A receive time as seconds since the first record.
  double t_rel_of(Timestamp t) const;
  // The frame shown at t seconds since the first record: the last one at or before it.
  std::optional<std::size_t> index_at(double t_rel) const;
  // The ball seen in frame i (the ball trail).
  std::optional<Eigen::Vector2d> ball_position(std::size_t i) const;

  // The frame's first SDA decision (yellow's carrier before blue's), equal to that row of
  // `skillscope decisions`; decision_count() counts every row.
  std::optional<skills::DecisionRow> decision(std::uint64_t frame_index) const;
  std::size_t decision_count() const;
  // Calls f with every decision row so far, in frame order (the decider waits meanwhile).
  void for_each_decision(const std::function<void(const skills::DecisionRow&)>& f) const;

  // The latest lanes (rebuilt as work progresses); never null after start().
  std::shared_ptr<const Lanes> lanes() const;
  // The latest events; final once progress().analysis_done.
  std::shared_ptr<const analyzers::LogAnalysis> analysis() const;
  ReplayProgress progress() const;
  // Problems met while reading, in order (a damaged log's fault is the last).
  std::vector<Error> problems() const;
  // Where the events came from: "analyzers", or the database and run they were read from.
  std::string events_source() const;
  // False once the log ended in a fault.
  bool complete() const;
  const skills::SkillsConfig& skills_config() const;
  std::size_t memory_bytes() const;  // frame cache and decisions

 private:
  struct Impl;
  explicit ReplaySession(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace skillscope::replay
