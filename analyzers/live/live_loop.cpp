#include "analyzers/live/live_loop.h"

#include <chrono>
#include <cstdio>

namespace skillscope::live {
namespace {

using Clock = std::chrono::steady_clock;

Duration since(Clock::time_point t) {
  return Duration::nanoseconds(
      std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t).count());
}

std::string seconds_text(Duration d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", d.to_seconds());
  return buf;
}

}  // namespace

LiveLoopResult run_live(net::UdpReceiver& receiver, LiveSession& session,
                        const LiveLoopOptions& o) {
  // Short enough that a quiet feed still gets its log flushed well within a second.
  const Duration wait = Duration::milliseconds(200);
  auto notice = [&](const std::string& text) {
    if (o.on_notice) o.on_notice(text);
  };
  auto last_packet = Clock::now();
  auto last_status = Clock::now();
  bool silence_noticed = false;
  for (;;) {
    auto d = receiver.receive(wait);
    if (!d) {
      if (receiver.stopped())
        return {receiver.interrupted() ? LiveEnd::kInterrupted : LiveEnd::kStopped, {}};
      if (auto f = session.flush(); !f) return {LiveEnd::kFailed, f.error()};
      const Duration silent = since(last_packet);
      if (o.silence_end && silent >= *o.silence_end) {
        notice("no packets for " + seconds_text(*o.silence_end) + " on " + o.listening +
               ": the run ends");
        return {LiveEnd::kSilent, {}};
      }
      if (!silence_noticed && silent >= o.silence_notice) {
        notice("no packets for " + seconds_text(o.silence_notice) + " on " + o.listening +
               " (is the sender running, and the interface the one it sends on?)");
        silence_noticed = true;
      }
    } else {
      last_packet = Clock::now();
      silence_noticed = false;
      if (auto a = session.add(o.streams.at(d->stream), d->received, d->bytes); !a)
        return {LiveEnd::kFailed, a.error()};
      if (session.take_half_time() && o.on_half_time) {
        if (auto h = o.on_half_time(session); !h)
          notice("the run at half-time was not stored: " + h.error().to_string());
      }
    }
    if (o.on_status && since(last_status) >= o.status_every) {
      o.on_status(session.status());
      last_status = Clock::now();
    }
  }
}

}  // namespace skillscope::live
