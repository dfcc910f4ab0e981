// Drives a live session from a UDP receiver: each datagram into the session, the status
// every so often, the run stored at half-time, a notice when the feeds fall silent, and
// an end on Ctrl+C, on a stop or after a silence.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/live/live_session.h"
#include "analyzers/live/streams.h"
#include "core/common/result.h"
#include "core/common/time.h"
#include "core/net/udp_receiver.h"

namespace skillscope::live {

struct LiveLoopOptions {
  std::vector<Stream> streams;  // the feed of each of the receiver's endpoints, in order
  std::string listening;        // the endpoints, for the silence notice
  Duration status_every = Duration::milliseconds(500);  // wall clock
  Duration silence_notice = Duration::seconds(5);       // no packet this long: a notice
  std::optional<Duration> silence_end;                  // ... and this long: the run ends
  std::function<void(const LiveStatus&)> on_status;
  std::function<void(const std::string&)> on_notice;
  // At each half-time break (LiveSession::take_half_time); an error is a notice, not an end.
  std::function<Status(LiveSession&)> on_half_time;
};

enum class LiveEnd { kInterrupted, kStopped, kSilent, kFailed };

struct LiveLoopResult {
  LiveEnd end = LiveEnd::kStopped;
  std::optional<Error> error;  // kFailed: the recorded log could not be written
};

// Runs until the receiver is stopped (stop(), SIGINT/SIGTERM with stop_on_interrupt), the
// feeds stay silent for silence_end, or the recorded log fails. The session is not
// finished: the caller does that (and stores the run).
LiveLoopResult run_live(net::UdpReceiver& receiver, LiveSession& session,
                        const LiveLoopOptions& options);

}  // namespace skillscope::live
