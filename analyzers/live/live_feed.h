// The league's feeds as a replay engine's frame feed: packets received and recorded by a
// live session on a thread of the feed's own, its frames handed to the replay session's
// indexer in order. What the GUI's live mode runs: the receiver, the recorder and the
// world builder of `skillscope live`, the frame cache, lanes and workers of a replay.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "analyzers/live/live_session.h"
#include "analyzers/live/live_status.h"
#include "analyzers/replay/replay_session.h"
#include "core/common/result.h"
#include "core/net/endpoint.h"
#include "core/net/udp_receiver.h"

namespace skillscope::live {

struct LiveFeedOptions {
  // Vision, referee and tracker, in that order.
  std::vector<net::Endpoint> endpoints;
  std::string interface_name;  // where the multicast groups are joined; empty: the system's
  // The world builder's options, the analyzers' and skills' configs, the recorded log.
  LiveOptions live;
  // Frames waiting for the indexer beyond this many are dropped (and counted): a bound on
  // memory should the indexer stop taking them.
  std::size_t max_queued_frames = 100000;
  // Stores the run (`--db`, as `skillscope live` does): at every half-time break with the
  // run so far, and at the end; empty: nothing is stored. Called on the feed's thread.
  std::function<Status(const analyzers::LogAnalysis&)> store;
};

struct LiveFeedState {
  LiveStatus status;      // as `skillscope live` shows it
  std::string listening;  // "vision 224.5.23.2:10006, referee ..., tracker ..."
  std::string record_path;
  // Wall-clock seconds since the last packet on any feed (since the feed opened when none
  // came yet).
  double silent_s = 0;
  std::uint64_t problems = 0;  // undecodable packets and vision oddities
  std::optional<Error> last_problem;
  std::uint64_t dropped_frames = 0;  // see max_queued_frames
  std::uint64_t overflowed = 0;      // datagrams the receiver dropped (the run fell behind)
  bool ended = false;                // no more packets are received (end() or stop())
  std::optional<Error> error;        // the recorded log could not be written: the run ended
  std::uint64_t stored = 0;          // runs stored through LiveFeedOptions::store
  std::optional<Error> store_error;  // the last store that failed (the run goes on)
};

class LiveFeed final : public replay::FrameFeed {
 public:
  // Binds the sockets and starts receiving. An address in use, an interface that does not
  // exist or a record file that cannot be created is the error, naming it.
  static Result<std::shared_ptr<LiveFeed>> open(LiveFeedOptions options);
  // Ends the run as end() does and waits for it: the recorded log is closed.
  ~LiveFeed() override;
  LiveFeed(const LiveFeed&) = delete;
  LiveFeed& operator=(const LiveFeed&) = delete;

  bool next(world::WorldFrame& out) override;
  // Stops receiving; next() returns false at once, frames not yet taken are dropped.
  void stop() override;
  std::optional<Timestamp> first_record_time() const override;
  bool complete() const override;

  // Stops receiving and ends the run: the open camera cycle fused, the recorded log closed;
  // next() hands out every frame left, then returns false. Returns at once.
  void end();
  // Blocks until the run has ended (after end(), stop() or a failed write).
  void wait_ended();
  LiveFeedState state() const;
  // The port the feed's endpoint `stream` is bound to (the chosen one for port 0).
  std::uint16_t local_port(std::size_t stream) const;

 private:
  LiveFeed() = default;
  void run();
  void push(const world::WorldFrame& f);

  LiveFeedOptions options_;
  std::optional<net::UdpReceiver> receiver_;
  std::optional<LiveSession> session_;  // the feed thread's alone while it runs
  std::string listening_;
  std::chrono::steady_clock::time_point opened_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<world::WorldFrame> queue_;
  LiveFeedState state_;
  std::optional<std::chrono::steady_clock::time_point> last_packet_;
  std::optional<Timestamp> first_;
  bool stopped_ = false;   // stop(): next() returns false at once
  bool finished_ = false;  // the run ended: no frame comes after those queued
  std::thread thread_;     // last: starts once the members above exist
};

}  // namespace skillscope::live
