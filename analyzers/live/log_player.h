// Plays a log onto the network feeds at its recorded pace (as ssl-log-player does): each
// vision, referee and tracker record is sent when its receive time comes, scaled by a speed.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <string>

#include "analyzers/live/streams.h"
#include "core/common/result.h"

namespace skillscope::live {

struct PlayOptions {
  double speed = 1;   // 2: twice as fast as recorded
  double from_s = 0;  // seconds after the log's first record to start at (a seek)
  bool loop = false;  // start again at from_s after the end, until stopped
  // With loop: how many plays at most (0: until stopped). For tests.
  std::uint64_t max_plays = 0;
};

struct PlayStats {
  std::uint64_t sent = 0;     // records sent
  std::uint64_t skipped = 0;  // before from_s, or of a type no feed carries
  std::uint64_t plays = 0;    // times the log was played (to the end or to the stop)
};

// Stops a play from another thread; the player's waits are on its condition variable.
class PlayStop {
 public:
  void stop();
  bool stopped() const;
  // Waits until `due` or a stop, whichever comes first; true when stopped.
  bool wait_until(std::chrono::steady_clock::time_point due);

 private:
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
};

using SendFn = std::function<Status(Stream, std::span<const std::uint8_t>)>;

class LogPlayer {
 public:
  // Reads `path` (plain or gzip) and calls `send` for each record at its time. A record
  // that jumps back in time (a new segment) is sent at once and the pace starts again
  // from it. Fails when the log cannot be opened, a send fails or the log is damaged
  // before its end (what was sent is counted in `stats`).
  static Status play(const std::string& path, const PlayOptions& options, const SendFn& send,
                     PlayStop& stop, PlayStats& stats);
};

}  // namespace skillscope::live
