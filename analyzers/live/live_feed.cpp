#include "analyzers/live/live_feed.h"

#include "analyzers/live/live_loop.h"

namespace skillscope::live {
namespace {

using Clock = std::chrono::steady_clock;

// How often the feed thread takes the session's status (and sees whether packets came).
constexpr auto kStatusEvery = Duration::milliseconds(100);

}  // namespace

Result<std::shared_ptr<LiveFeed>> LiveFeed::open(LiveFeedOptions options) {
  if (options.endpoints.size() != kStreams.size())
    return Error{"live", std::nullopt,
                 "a live feed needs the vision, referee and tracker endpoints"};
  std::shared_ptr<LiveFeed> f(new LiveFeed);
  auto receiver = net::UdpReceiver::open(options.endpoints, options.interface_name);
  if (!receiver) return receiver.error();
  f->receiver_.emplace(std::move(receiver).value());
  for (std::size_t i = 0; i < kStreams.size(); ++i) {
    // The port bound, which is the one asked for unless that was 0.
    const net::Endpoint bound{options.endpoints[i].address, f->receiver_->local_port(i)};
    f->listening_ +=
        (i == 0 ? "" : ", ") + std::string(stream_name(kStreams[i])) + " " + bound.to_string();
  }
  LiveFeed* raw = f.get();
  auto user_problem = options.live.analysis.world.on_problem;
  options.live.analysis.world.on_problem = [raw, user_problem](const Error& e) {
    {
      std::lock_guard lock(raw->mu_);
      ++raw->state_.problems;
      raw->state_.last_problem = e;
    }
    if (user_problem) user_problem(e);
  };
  options.live.analysis.on_frame = [raw](const world::WorldFrame& frame) { raw->push(frame); };
  auto session = LiveSession::start(options.live);
  if (!session) return session.error();
  f->session_.emplace(std::move(session).value());
  f->state_.listening = f->listening_;
  f->state_.record_path = options.live.record_path;
  f->options_ = std::move(options);
  f->opened_ = Clock::now();
  f->thread_ = std::thread([raw] { raw->run(); });
  return f;
}

LiveFeed::~LiveFeed() {
  end();
  if (thread_.joinable()) thread_.join();
}

void LiveFeed::push(const world::WorldFrame& frame) {
  {
    std::lock_guard lock(mu_);
    if (!first_) first_ = session_->first_record_time();
    if (stopped_) return;
    if (queue_.size() >= options_.max_queued_frames) {
      ++state_.dropped_frames;
      return;
    }
    queue_.push_back(frame);
  }
  cv_.notify_all();
}

void LiveFeed::run() {
  LiveLoopOptions loop;
  loop.streams = {kStreams.begin(), kStreams.end()};
  loop.listening = listening_;
  loop.status_every = kStatusEvery;
  loop.on_status = [this](const LiveStatus& s) {
    std::lock_guard lock(mu_);
    if (s.packets != state_.status.packets) last_packet_ = Clock::now();
    state_.status = s;
  };
  const auto store = [this](Result<analyzers::LogAnalysis> la) -> Status {
    const Status s = la ? options_.store(*la) : Status(la.error());
    std::lock_guard lock(mu_);
    if (s)
      ++state_.stored;
    else
      state_.store_error = s.error();
    return s;
  };
  if (options_.store)
    loop.on_half_time = [store](LiveSession& s) -> Status { return store(s.snapshot()); };
  const auto ended = run_live(*receiver_, *session_, loop);
  // The frames of the open camera cycle come out of finish() through push().
  auto finished = session_->finish();
  if (options_.store && finished) (void)store(std::move(finished));  // a failure is in state()
  const auto status = session_->status();
  {
    std::lock_guard lock(mu_);
    if (status.packets != state_.status.packets) last_packet_ = Clock::now();
    state_.status = status;
    state_.ended = true;
    if (ended.error)
      state_.error = ended.error;
    else if (!finished)
      state_.error = finished.error();
    finished_ = true;
  }
  cv_.notify_all();
}

bool LiveFeed::next(world::WorldFrame& out) {
  std::unique_lock lock(mu_);
  cv_.wait(lock, [&] { return stopped_ || finished_ || !queue_.empty(); });
  if (stopped_ || queue_.empty()) return false;
  out = std::move(queue_.front());
  queue_.pop_front();
  return true;
}

void LiveFeed::stop() {
  {
    std::lock_guard lock(mu_);
    stopped_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  end();
}

void LiveFeed::end() {
  if (receiver_) receiver_->stop();  // none when open() failed
}

void LiveFeed::wait_ended() {
  if (!thread_.joinable()) return;
  std::unique_lock lock(mu_);
  cv_.wait(lock, [&] { return finished_; });
}

std::optional<Timestamp> LiveFeed::first_record_time() const {
  std::lock_guard lock(mu_);
  return first_;
}

bool LiveFeed::complete() const {
  std::lock_guard lock(mu_);
  return !state_.error.has_value();
}

LiveFeedState LiveFeed::state() const {
  LiveFeedState out;
  {
    std::lock_guard lock(mu_);
    out = state_;
    const auto since = last_packet_.value_or(opened_);
    out.silent_s = std::chrono::duration<double>(Clock::now() - since).count();
  }
  out.overflowed = receiver_ ? receiver_->overflowed() : 0;
  return out;
}

std::uint16_t LiveFeed::local_port(std::size_t stream) const {
  return receiver_->local_port(stream);
}

}  // namespace skillscope::live
