#include "analyzers/live/log_player.h"

#include <chrono>
#include <optional>

#include "core/log/log_reader.h"

namespace skillscope::live {

void PlayStop::stop() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
}

bool PlayStop::stopped() const {
  std::lock_guard lock(mu_);
  return stop_;
}

bool PlayStop::wait_until(std::chrono::steady_clock::time_point due) {
  std::unique_lock lock(mu_);
  return cv_.wait_until(lock, due, [&] { return stop_; });
}

namespace {

using Clock = std::chrono::steady_clock;

// One pass over the log, to its end or to a stop.
Status play_once(const std::string& path, const PlayOptions& o, const SendFn& send, PlayStop& stop,
                 PlayStats& stats) {
  auto reader = log::LogReader::open(path);
  if (!reader) return reader.error();
  std::optional<Timestamp> first;
  // The pace's anchor: this receive time is sent at this wall-clock time.
  std::optional<Timestamp> anchor_log;
  Clock::time_point anchor_wall;
  std::uint32_t segment = 0;
  bool started = false;
  while (auto rec = reader->next()) {
    if (!first) first = rec->timestamp;
    const auto stream = stream_of(rec->type);
    // from_s is a seek: once a record at or after it was reached, every later one is sent
    // (a segment stamped earlier included).
    if (!started && (rec->timestamp - *first).to_seconds() >= o.from_s) started = true;
    if (!stream || !started) {
      ++stats.skipped;
      continue;
    }
    if (!anchor_log || rec->segment != segment || rec->timestamp < *anchor_log) {
      anchor_log = rec->timestamp;
      anchor_wall = Clock::now();
      segment = rec->segment;
    }
    const double after_s = (rec->timestamp - *anchor_log).to_seconds() / o.speed;
    const auto due = anchor_wall + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(after_s));
    if (stop.wait_until(due)) return Status::Ok();
    if (auto s = send(*stream, rec->payload); !s) return s;
    ++stats.sent;
  }
  if (reader->problem() && reader->problem()->severity == Severity::kError)
    return *reader->problem();
  return Status::Ok();
}

}  // namespace

Status LogPlayer::play(const std::string& path, const PlayOptions& o, const SendFn& send,
                       PlayStop& stop, PlayStats& stats) {
  if (!(o.speed > 0))
    return Error::of(ErrorCode::kInvalidArgument, "--speed", std::nullopt, "must be above 0");
  do {
    if (auto s = play_once(path, o, send, stop, stats); !s) return s;
    ++stats.plays;
  } while (o.loop && !stop.stopped() && (o.max_plays == 0 || stats.plays < o.max_plays));
  return Status::Ok();
}

}  // namespace skillscope::live
