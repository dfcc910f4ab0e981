// The API the analyzers consume: a log path in, WorldFrames out one at a time.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/log/log_reader.h"
#include "core/world/world_builder.h"
#include "core/world/world_frame.h"
#include "core/world/world_options.h"

namespace skillscope::world {

// Streams a log (plain or gzip, types 2-5) with bounded memory. Damaged records and
// vision oddities go to options.on_problem; the stream goes on where it can.
class WorldStream {
 public:
  // Fails only when the log cannot be opened (missing file, bad header).
  static Result<WorldStream> open(const std::string& path, WorldOptions options);

  // The next frame inside the time window, or nullopt at the end of the log (or past
  // options.to_s).
  std::optional<WorldFrame> next();
  // The same into `out`, false at the end. Reusing one frame across calls allocates
  // nothing per frame (its buffers go back to the stream).
  bool next(WorldFrame& out);

  // Calls f(const WorldFrame&) for every remaining frame; returns how many there were.
  template <typename F>
  std::uint64_t for_each(F&& f) {
    std::uint64_t n = 0;
    WorldFrame frame;
    while (next(frame)) {
      f(static_cast<const WorldFrame&>(frame));
      ++n;
    }
    return n;
  }

  const WorldStats& stats() const { return builder_.stats(); }
  // False when the log ended in a fault (truncated or corrupt; already reported).
  bool complete() const { return !reader_.problem().has_value(); }
  // Bytes of the file read so far (compressed bytes for gzip), for progress.
  std::uint64_t file_bytes_consumed() const { return reader_.file_bytes_consumed(); }
  // Receive time of the log's first record, the origin of from_s / to_s.
  std::optional<Timestamp> first_record_time() const { return first_; }

 private:
  WorldStream(log::LogReader reader, WorldOptions options);

  log::LogReader reader_;
  WorldOptions options_;
  WorldBuilder builder_;
  std::optional<Timestamp> first_;
  bool finished_ = false;
  bool past_window_ = false;
};

}  // namespace skillscope::world
