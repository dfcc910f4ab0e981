// A live run: packets in as they arrive, each turned into the log record a recorder would
// write, recorded (optionally) and fed to the same world builder, analyzers and SDA the
// log commands use; what the run has found so far out.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "analyzers/live/live_status.h"
#include "analyzers/live/streams.h"
#include "analyzers/log_analysis.h"
#include "core/common/result.h"
#include "core/common/time.h"

namespace skillscope::live {

struct LiveOptions {
  // As `analyze` is given them (config, skills, world source); analysis.world.on_problem
  // receives every problem of the run (undecodable packets among them).
  analyzers::LogAnalysisOptions analysis;
  // The log written as the packets arrive (gzip when it ends in .gz); empty: none.
  std::string record_path;
  // The recorded log is flushed when this much receive time has passed since the last
  // flush (and by flush()), so that a crash loses less than a second.
  Duration flush_every = Duration::milliseconds(250);
};

// Owned and called by one thread.
class LiveSession {
 public:
  // Creates the recorded log if one is asked for; fails naming it when it cannot.
  static Result<LiveSession> start(LiveOptions options);
  LiveSession(LiveSession&&) noexcept;
  LiveSession& operator=(LiveSession&&) noexcept;
  ~LiveSession();

  // One packet of `stream` received at `received`: recorded, then fed to the world
  // builder; the frames it completes go through every analyzer and the SDA. A packet that
  // does not decode is counted and reported through on_problem, never fatal; only a
  // failed write of the recorded log is an error.
  Status add(Stream stream, Timestamp received, std::span<const std::uint8_t> payload);
  // Asks for the recorded log to be handed to the system (a no-op without one); an
  // earlier failed write is the error.
  Status flush();

  // The figures so far, per team.
  LiveStatus status() const;
  // True once, at the first frame of each half-time break (NORMAL_HALF_TIME,
  // EXTRA_HALF_TIME) since the last call: time to store the run so far.
  bool take_half_time();
  // The analysis as it stands, the recorded log flushed and named (path and content hash),
  // as `analyze` of that log would give it.
  Result<analyzers::LogAnalysis> snapshot();
  // Ends the run: the open camera cycle fused, every analyzer finished, the recorded log
  // closed and named. Call once; add() fails after it.
  Result<analyzers::LogAnalysis> finish();

  const std::string& record_path() const;
  // Receive time of the run's first packet (the recorded log's first record); nullopt
  // before any.
  std::optional<Timestamp> first_record_time() const;

 private:
  struct State;
  explicit LiveSession(std::unique_ptr<State> s);
  std::unique_ptr<State> s_;
};

}  // namespace skillscope::live
