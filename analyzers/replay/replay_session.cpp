#include "analyzers/replay/replay_session.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <shared_mutex>
#include <thread>

#include "analyzers/replay/chunked_store.h"
#include "analyzers/replay/decision_lookup.h"
#include "analyzers/replay/thread_priority.h"
#include "analyzers/replay/frame_cache.h"
#include "analyzers/store/run_reader.h"
#include "core/world/world_stream.h"

namespace skillscope::replay {
namespace {

using Clock = std::chrono::steady_clock;
// How often the workers publish lanes and events for the GUI to pick up.
constexpr auto kPublishEvery = std::chrono::milliseconds(200);
constexpr std::size_t kWakeEvery = 256;

// A log file as a feed: the world stream the CLI reads.
class LogFeed final : public FrameFeed {
 public:
  explicit LogFeed(world::WorldStream stream) : stream_(std::move(stream)) {}
  bool next(world::WorldFrame& out) override {
    const bool more = !stopped_ && stream_.next(out);
    bytes_ = stream_.file_bytes_consumed();
    return more;
  }
  void stop() override { stopped_ = true; }
  std::optional<Timestamp> first_record_time() const override {
    return stream_.first_record_time();
  }
  bool complete() const override { return stream_.complete(); }
  std::uint64_t bytes() const { return bytes_; }

 private:
  world::WorldStream stream_;
  std::atomic<bool> stopped_{false};
  std::uint64_t bytes_ = 0;
};

}  // namespace

struct ReplaySession::Impl {
  std::string path;
  ReplayOptions options;
  std::uint64_t file_size = 1;
  std::shared_ptr<FrameFeed> feed;  // a LogFeed unless the session is live
  LogFeed* log = nullptr;           // feed, when it is a log

  mutable std::shared_mutex frames_mu;  // cache, origin
  FrameCache cache;
  std::optional<Timestamp> origin;
  // Notified when frames arrive (every kWakeEvery), a worker finishes or stop() is called;
  // each of those changes under frames_mu, so that no waiter misses its wake-up.
  mutable std::condition_variable_any changed_cv;

  mutable std::mutex rows_mu;
  ChunkedStore<skills::DecisionRow, std::size_t{1} << 13> rows;  // in frame order

  mutable std::mutex lanes_mu;  // builder
  std::optional<LaneBuilder> builder;
  mutable std::mutex publish_mu;  // the published pointers
  std::shared_ptr<const Lanes> lanes = std::make_shared<Lanes>();
  std::shared_ptr<const analyzers::LogAnalysis> analysis =
      std::make_shared<analyzers::LogAnalysis>();

  mutable std::mutex problems_mu;
  std::vector<Error> problems;

  // The database lookup's result, handed from the lookup thread to the indexer.
  std::mutex lookup_mu;
  std::optional<analyzers::store::StoredRun> looked_up;
  std::atomic<std::uint64_t> lookup_bytes{0};

  std::atomic<std::uint64_t> bytes_read{0};
  std::atomic<bool> frames_done{false}, analysis_done{false}, decisions_done{false};
  bool use_lookup = false;  // set by start() before any worker runs
  std::atomic<bool> lookup_done{true};
  std::atomic<bool> cancel{false};
  std::atomic<bool> complete{true};
  std::thread indexer, decider, lookup;

  // Sets `flag` under frames_mu and wakes every waiter.
  void signal(std::atomic<bool>& flag) {
    {
      std::unique_lock lock(frames_mu);
      flag = true;
    }
    changed_cv.notify_all();
  }
  // Blocks until `ready` holds (read under frames_mu): true; false at once when the session
  // or `stop` stops, even if it holds (a stopped reader takes nothing more).
  template <typename Ready>
  bool wait_until(const std::stop_token& stop, Ready ready) const {
    std::shared_lock lock(frames_mu);
    changed_cv.wait(lock, stop, [&] { return cancel || ready(); });
    return !cancel && !stop.stop_requested() && ready();
  }

  void publish_lanes() {
    auto snap = [&] {
      std::lock_guard lock(lanes_mu);
      return builder ? std::make_shared<const Lanes>(builder->snapshot())
                     : std::make_shared<const Lanes>();
    }();
    std::lock_guard lock(publish_mu);
    lanes = std::move(snap);
  }

  void publish_events(const analyzers::AnalysisResult& result,
                      const std::vector<analyzers::ThreatEpisode>& threats,
                      std::shared_ptr<const analyzers::LogAnalysis> full) {
    {
      std::lock_guard lock(lanes_mu);
      if (builder) builder->set_events(result, threats);
    }
    std::lock_guard lock(publish_mu);
    analysis = std::move(full);
  }

  // The stored run's events when options.database has one (problems say why not).
  std::optional<analyzers::store::StoredRun> stored_events();
  void problem(std::string message, Severity severity = Severity::kWarning) {
    std::lock_guard lock(problems_mu);
    problems.push_back(Error{options.database, std::nullopt, std::move(message), severity});
  }
  std::string events_source = "analyzers";

  void look_up();
  // Takes the lookup's result once: with a stored run its events replace the analyzer's.
  void take_lookup(std::optional<analyzers::FrameAnalyzer>& analyzer);
  void index();
  void decide();
};

std::optional<analyzers::store::StoredRun> ReplaySession::Impl::stored_events() {
  if (!std::filesystem::is_regular_file(options.database)) {
    problem("no such database; running the analyzers");
    return std::nullopt;
  }
  auto db = analyzers::store::Database::open(options.database);
  if (!db) {
    problem(db.error().message + "; running the analyzers");
    return std::nullopt;
  }
  auto hash = analyzers::log_content_hash(path, [this](std::uint64_t bytes) {
    lookup_bytes = bytes;
    return !cancel;
  });
  if (!hash) {
    if (!cancel) problem(hash.error().to_string() + "; running the analyzers");
    return std::nullopt;
  }
  auto run = analyzers::store::read_run(*db, *hash, options.config_hash);
  if (!run) {
    problem(run.error().message + "; running the analyzers");
    return std::nullopt;
  }
  if (!*run) {
    problem("holds no run of this log with config " + options.config_hash +
            "; running the analyzers");
    return std::nullopt;
  }
  return std::move(**run);
}

// On a thread of its own: hashing a long log takes a while, and the indexer (with the
// analyzers, in case the database has no run) goes on meanwhile.
void ReplaySession::Impl::look_up() {
  lower_thread_priority(options.worker_nice);
  auto run = stored_events();
  {
    std::lock_guard lock(lookup_mu);
    looked_up = std::move(run);
  }
  signal(lookup_done);
}

void ReplaySession::Impl::take_lookup(std::optional<analyzers::FrameAnalyzer>& analyzer) {
  std::optional<analyzers::store::StoredRun> stored;
  {
    std::lock_guard lock(lookup_mu);
    stored = std::move(looked_up);
    looked_up.reset();
  }
  if (!stored) return;
  analyzer.reset();
  {
    std::lock_guard lock(problems_mu);
    events_source = options.database + " (run " + std::to_string(stored->run_id) + ")";
  }
  // Stored events are whole from the start.
  auto full = std::make_shared<analyzers::LogAnalysis>();
  full->log.path = path;
  full->result = std::move(stored->result);
  full->threats = std::move(stored->threats);
  publish_events(full->result, full->threats, full);
}

void ReplaySession::Impl::index() {
  lower_thread_priority(options.worker_nice);
  std::optional<analyzers::FrameAnalyzer> analyzer;
  if (options.analysis) {
    analyzers::LogAnalysisOptions ao;
    ao.config = options.analyzers;
    ao.skills = options.skills;
    analyzer.emplace(ao);
  }
  bool lookup_pending = use_lookup;
  auto last_publish = Clock::now();
  world::WorldFrame frame;
  while (!cancel && feed->next(frame)) {
    cache.prepare(frame);  // the indexer is the cache's one writer
    {
      std::unique_lock lock(frames_mu);
      if (!origin) origin = feed->first_record_time().value_or(frame.time);
      cache.append(frame);
    }
    // The decider takes frames in batches: waking it for each would cost a syscall a frame.
    if (cache.size() % kWakeEvery == 1) changed_cv.notify_all();  // also on the first frame
    {
      std::lock_guard lock(lanes_mu);
      if (!builder) builder.emplace(*origin, options.analyzers);
      builder->add_frame(frame);
    }
    // Once the lookup is over (the lanes' origin is known by now): stored events or not.
    if (lookup_pending && lookup_done) {
      lookup_pending = false;
      take_lookup(analyzer);
    }
    if (analyzer) analyzer->on_frame(frame);
    if (log) bytes_read = log->bytes();
    if (Clock::now() - last_publish > kPublishEvery) {
      if (analyzer) {
        auto partial = std::make_shared<analyzers::LogAnalysis>();
        partial->result = analyzer->partial();
        partial->threats = analyzer->threats_so_far();
        publish_events(partial->result, partial->threats, partial);
      }
      publish_lanes();
      last_publish = Clock::now();
    }
  }
  complete = feed->complete();
  bytes_read = file_size;
  signal(frames_done);
  if (lookup_pending && wait_until({}, [&] { return lookup_done.load(); })) take_lookup(analyzer);
  if (analyzer && !cancel) {
    auto full = std::make_shared<analyzers::LogAnalysis>();
    full->log.path = path;
    analyzer->finish(*full);
    full->complete = complete;
    {
      std::lock_guard lock(problems_mu);
      full->problems = problems;
    }
    publish_events(full->result, full->threats, full);
  }
  publish_lanes();
  signal(analysis_done);
}

void ReplaySession::Impl::decide() {
  lower_thread_priority(options.worker_nice);
  std::size_t next = 0;
  skills::FrameSource source = [&](world::WorldFrame& out) {
    std::shared_lock lock(frames_mu);
    changed_cv.wait(lock, [&] { return cancel || next < cache.size() || frames_done; });
    if (cancel || next >= cache.size()) return false;
    cache.frame(next++, out);
    return true;
  };
  skills::DecisionRunOptions opt;
  opt.jobs = options.decision_jobs;
  // A feed's frames come as the game goes: each decided as it arrives, not by the chunk.
  opt.streaming = log == nullptr;
  opt.origin = [&](const world::WorldFrame& first) {
    std::shared_lock lock(frames_mu);
    return origin.value_or(first.time);
  };
  const skills::PlannerTargets targets;
  auto last_publish = Clock::now();
  skills::run_decisions(source, targets, options.skills, opt, [&](const skills::DecisionRow& row) {
    rows.prepare(1);  // the decider is the rows' one writer
    {
      std::lock_guard lock(rows_mu);
      rows.push_back(row);
    }
    {
      std::lock_guard lock(lanes_mu);
      if (builder) builder->add_decision(row);
    }
    if (Clock::now() - last_publish > kPublishEvery) {
      publish_lanes();
      last_publish = Clock::now();
    }
  });
  publish_lanes();
  signal(decisions_done);
}

Result<std::unique_ptr<ReplaySession>> ReplaySession::open(const std::string& path,
                                                           ReplayOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  Impl* raw = impl.get();
  auto user_problem = options.world.on_problem;
  options.world.on_problem = [raw, user_problem](const Error& e) {
    {
      std::lock_guard lock(raw->problems_mu);
      raw->problems.push_back(e);
    }
    if (user_problem) user_problem(e);
  };
  impl->options = std::move(options);
  auto stream = world::WorldStream::open(path, impl->options.world);
  if (!stream) return stream.error();
  auto log = std::make_shared<LogFeed>(std::move(stream.value()));
  impl->log = log.get();
  impl->feed = std::move(log);
  std::error_code ec;
  impl->file_size = std::max<std::uint64_t>(1, std::filesystem::file_size(path, ec));
  return std::unique_ptr<ReplaySession>(new ReplaySession(std::move(impl)));
}

std::unique_ptr<ReplaySession> ReplaySession::open_feed(std::string name,
                                                        std::shared_ptr<FrameFeed> feed,
                                                        ReplayOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->path = std::move(name);
  impl->options = std::move(options);
  impl->options.database.clear();
  impl->feed = std::move(feed);
  return std::unique_ptr<ReplaySession>(new ReplaySession(std::move(impl)));
}

ReplaySession::ReplaySession(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ReplaySession::~ReplaySession() {
  stop();
  wait();
}

void ReplaySession::start() {
  if (impl_->indexer.joinable()) return;
  if (!impl_->options.decisions) impl_->decisions_done = true;
  if (!impl_->options.analysis) impl_->analysis_done = true;
  // The lookup starts first: the indexer asks whether it runs.
  if (impl_->options.analysis && !impl_->options.database.empty()) {
    impl_->use_lookup = true;
    impl_->lookup_done = false;
    impl_->lookup = std::thread([this] { impl_->look_up(); });
  }
  impl_->indexer = std::thread([this] { impl_->index(); });
  if (impl_->options.decisions) impl_->decider = std::thread([this] { impl_->decide(); });
}

void ReplaySession::wait() {
  if (impl_->indexer.joinable()) impl_->indexer.join();
  if (impl_->lookup.joinable()) impl_->lookup.join();
  if (impl_->decider.joinable()) impl_->decider.join();
}

void ReplaySession::stop() {
  impl_->signal(impl_->cancel);
  impl_->feed->stop();
}

bool ReplaySession::wait_first_frame(std::stop_token stop) const { return wait_frame(0, stop); }

bool ReplaySession::wait_frame(std::size_t i, std::stop_token stop) const {
  // Once indexing ended, the answer is whether the frame exists.
  return impl_->wait_until(stop, [&] { return i < impl_->cache.size() || impl_->frames_done; }) &&
         frame_count() > i;
}

bool ReplaySession::wait_decisions(std::stop_token stop) const {
  return impl_->wait_until(stop, [&] { return impl_->decisions_done.load(); });
}

const std::string& ReplaySession::path() const { return impl_->path; }

std::size_t ReplaySession::frame_count() const {
  std::shared_lock lock(impl_->frames_mu);
  return impl_->cache.size();
}

bool ReplaySession::frame(std::size_t i, world::WorldFrame& out) const {
  std::shared_lock lock(impl_->frames_mu);
  if (i >= impl_->cache.size()) return false;
  impl_->cache.frame(i, out);
  return true;
}

double ReplaySession::t_rel(std::size_t i) const {
  std::shared_lock lock(impl_->frames_mu);
  if (i >= impl_->cache.size() || !impl_->origin) return 0;
  return (impl_->cache.time(i) - *impl_->origin).to_seconds();
}

std::optional<Timestamp> ReplaySession::origin() const {
  std::shared_lock lock(impl_->frames_mu);
  return impl_->origin;
}

double ReplaySession::t_rel_of(Timestamp t) const {
  std::shared_lock lock(impl_->frames_mu);
  return impl_->origin ? (t - *impl_->origin).to_seconds() : 0.0;
}

std::optional<std::size_t> ReplaySession::index_at(double t) const {
  std::shared_lock lock(impl_->frames_mu);
  if (!impl_->origin) return std::nullopt;
  return impl_->cache.index_at(*impl_->origin + Duration::seconds(t));
}

std::optional<Eigen::Vector2d> ReplaySession::ball_position(std::size_t i) const {
  std::shared_lock lock(impl_->frames_mu);
  if (i >= impl_->cache.size() || !impl_->cache.ball_seen(i)) return std::nullopt;
  return impl_->cache.ball(i);
}

std::optional<skills::DecisionRow> ReplaySession::decision(std::uint64_t frame_index) const {
  std::lock_guard lock(impl_->rows_mu);
  return decision_of_frame(impl_->rows, frame_index);
}

std::size_t ReplaySession::decision_count() const {
  std::lock_guard lock(impl_->rows_mu);
  return impl_->rows.size();
}

void ReplaySession::for_each_decision(
    const std::function<void(const skills::DecisionRow&)>& f) const {
  std::lock_guard lock(impl_->rows_mu);
  for (std::size_t i = 0; i < impl_->rows.size(); ++i) f(impl_->rows[i]);
}

std::shared_ptr<const Lanes> ReplaySession::lanes() const {
  std::lock_guard lock(impl_->publish_mu);
  return impl_->lanes;
}

std::shared_ptr<const analyzers::LogAnalysis> ReplaySession::analysis() const {
  std::lock_guard lock(impl_->publish_mu);
  return impl_->analysis;
}

ReplayProgress ReplaySession::progress() const {
  ReplayProgress p;
  p.fraction = std::min(
      1.0, static_cast<double>(impl_->bytes_read.load()) / static_cast<double>(impl_->file_size));
  p.frames = frame_count();
  p.frames_done = impl_->frames_done;
  p.analysis_done = impl_->analysis_done;
  p.decisions_done = impl_->decisions_done;
  p.live = impl_->log == nullptr;
  p.looking_up = !impl_->lookup_done;
  p.lookup_fraction = std::min(
      1.0, static_cast<double>(impl_->lookup_bytes.load()) / static_cast<double>(impl_->file_size));
  return p;
}

std::vector<Error> ReplaySession::problems() const {
  std::lock_guard lock(impl_->problems_mu);
  return impl_->problems;
}

std::string ReplaySession::events_source() const {
  std::lock_guard lock(impl_->problems_mu);
  return impl_->events_source;
}

bool ReplaySession::complete() const { return impl_->complete; }

const skills::SkillsConfig& ReplaySession::skills_config() const { return impl_->options.skills; }

std::size_t ReplaySession::memory_bytes() const {
  std::size_t n = 0;
  {
    std::shared_lock lock(impl_->frames_mu);
    n += impl_->cache.bytes();
  }
  std::lock_guard lock(impl_->rows_mu);
  n += impl_->rows.bytes();
  for (std::size_t i = 0; i < impl_->rows.size(); ++i)
    n += impl_->rows[i].command.path.capacity() * sizeof(skills::Vec2);
  return n;
}

}  // namespace skillscope::replay
