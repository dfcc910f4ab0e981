#include "analyzers/replay/variant_run.h"

#include <chrono>
#include <filesystem>
#include <mutex>
#include <stop_token>
#include <thread>

#include "analyzers/compare/comparison_reader.h"
#include "analyzers/log_analysis.h"
#include "analyzers/replay/chunked_store.h"
#include "analyzers/replay/decision_lookup.h"
#include "analyzers/replay/thread_priority.h"
#include "analyzers/replay/variant_lanes.h"

namespace skillscope::replay {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPublishEvery = std::chrono::milliseconds(200);

}  // namespace

double VariantResult::agreement() const {
  return carrier_frames == 0
             ? 1.0
             : static_cast<double>(agree_frames) / static_cast<double>(carrier_frames);
}

struct VariantRun::Impl {
  std::shared_ptr<const ReplaySession> session;
  VariantOptions options;
  mutable std::mutex rows_mu;
  ChunkedStore<skills::DecisionRow, std::size_t{1} << 13> rows;  // B's, in frame order
  std::vector<analyzers::VariantDecision> decided;               // the same, compact
  mutable std::mutex publish_mu;
  std::shared_ptr<const VariantResult> result = std::make_shared<VariantResult>();
  std::vector<Error> problems;
  std::atomic<std::uint64_t> frames{0};
  std::atomic<bool> decided_all{false}, done{false};
  std::optional<analyzers::StoredComparison> stored;
  std::mutex worker_mu;          // wait() from more than one thread joins once
  std::jthread worker;           // stopped and joined by ~VariantRun before any member goes
  std::stop_source stop_source;  // the worker's, so that stop() never touches the thread

  Impl(std::shared_ptr<const ReplaySession> s, VariantOptions o)
      : session(std::move(s)), options(std::move(o)) {}

  void publish(std::shared_ptr<const VariantResult> r) {
    std::lock_guard lock(publish_mu);
    result = std::move(r);
  }
  void problem(std::string message) {
    std::lock_guard lock(publish_mu);
    problems.push_back(
        Error{options.database, std::nullopt, std::move(message), Severity::kWarning});
  }
  // The partial result: the stored spans (if any) and B's lane so far.
  void publish_partial() {
    auto r = std::make_shared<VariantResult>();
    if (stored) {
      take_stored(*r);
      r->divergence = divergence_lane(r->spans);
    }
    r->b = decision_lane(decided, LaneKind::kVariantB, origin());
    publish(std::move(r));
  }
  Timestamp origin() const { return session->origin().value_or(Timestamp{}); }
  // The spans and agreement of the comparison read from the database.
  void take_stored(VariantResult& r) const {
    r.source = options.database + " (comparison " + std::to_string(stored->id) + ")";
    r.stored = true;
    r.carrier_frames = stored->carrier_frames;
    r.agree_frames = stored->agree_frames;
    r.spans = by_start(stored->spans, origin());
  }
  void read_stored(const std::stop_token& stop);
  void run(const std::stop_token& stop);
};

void VariantRun::Impl::read_stored(const std::stop_token& stop) {
  if (options.database.empty()) return;
  if (!std::filesystem::is_regular_file(options.database)) {
    problem("no such database; computing the comparison");
    return;
  }
  auto db = analyzers::store::Database::open_read_only(options.database);
  if (!db) {
    problem(db.error().message + "; computing the comparison");
    return;
  }
  auto hash = analyzers::log_content_hash(session->path(),
                                          [&](std::uint64_t) { return !stop.stop_requested(); });
  if (!hash) {
    problem(hash.error().to_string() + "; computing the comparison");
    return;
  }
  auto c = analyzers::read_comparison(*db, *hash, options.baseline_hash, options.config_hash,
                                      "both", session->origin().value_or(Timestamp{}));
  if (!c) {
    problem(c.error().to_string() + "; computing the comparison");
    return;
  }
  if (!*c) {
    problem("holds no comparison of this log with configs " + options.baseline_hash + " and " +
            options.config_hash + "; computing it");
    return;
  }
  stored = std::move(**c);
}

void VariantRun::Impl::run(const std::stop_token& stop) {
  lower_thread_priority(options.worker_nice);
  session->wait_first_frame(stop);
  if (stop.stop_requested()) return;
  read_stored(stop);
  if (stop.stop_requested()) return;
  publish_partial();
  std::size_t next = 0;
  skills::FrameSource source = [&](world::WorldFrame& out) {
    // Woken by the session as frames arrive; false at the log's end or on a stop.
    if (!session->wait_frame(next, stop) || !session->frame(next, out)) return false;
    ++next;
    frames = next;
    return true;
  };
  skills::DecisionRunOptions opt;
  opt.jobs = options.jobs;
  opt.origin = [&](const world::WorldFrame& first) {
    return session->origin().value_or(first.time);
  };
  const skills::PlannerTargets targets;
  auto last = Clock::now();
  skills::run_decisions(source, targets, options.skills, opt, [&](const skills::DecisionRow& row) {
    rows.prepare(1);  // the worker is the rows' one writer
    {
      std::lock_guard lock(rows_mu);
      rows.push_back(row);
    }
    decided.push_back(analyzers::to_variant_decision(row));
    if (Clock::now() - last > kPublishEvery) {
      publish_partial();
      last = Clock::now();
    }
  });
  if (stop.stop_requested()) return;
  decided_all = true;
  publish_partial();
  // A's decisions are the session's: wait for its decider to finish.
  if (!session->wait_decisions(stop)) return;
  std::vector<analyzers::VariantDecision> a;
  a.reserve(session->decision_count());
  session->for_each_decision(
      [&](const skills::DecisionRow& r) { a.push_back(analyzers::to_variant_decision(r)); });
  auto r = std::make_shared<VariantResult>();
  r->a = decision_lane(a, LaneKind::kVariantA, origin());
  r->b = decision_lane(decided, LaneKind::kVariantB, origin());
  r->final = true;
  if (stored) {
    take_stored(*r);
  } else {
    const auto c = analyzers::compare_decisions(a, decided, options.merge_gap_s);
    r->source = "computed";
    r->carrier_frames = c.carrier_frames;
    r->agree_frames = c.agree_frames;
    r->spans = by_start(c.spans, origin());
  }
  r->divergence = divergence_lane(r->spans);
  publish(std::move(r));
  done = true;
}

VariantRun::VariantRun(std::shared_ptr<const ReplaySession> session, VariantOptions options)
    : impl_(std::make_unique<Impl>(std::move(session), std::move(options))) {
  Impl* impl = impl_.get();
  impl_->worker = std::jthread([impl](std::stop_token stop) { impl->run(stop); });
  impl_->stop_source = impl_->worker.get_stop_source();
}

VariantRun::~VariantRun() {
  stop();
  wait();
}

void VariantRun::stop() { impl_->stop_source.request_stop(); }

const VariantOptions& VariantRun::options() const { return impl_->options; }

VariantProgress VariantRun::progress() const {
  VariantProgress p;
  p.frames = impl_->frames;
  {
    std::lock_guard lock(impl_->rows_mu);
    p.decisions = impl_->rows.size();
  }
  p.decided = impl_->decided_all;
  p.done = impl_->done;
  return p;
}

std::optional<skills::DecisionRow> VariantRun::decision(std::uint64_t frame_index) const {
  std::lock_guard lock(impl_->rows_mu);
  return decision_of_frame(impl_->rows, frame_index);
}

std::shared_ptr<const VariantResult> VariantRun::result() const {
  std::lock_guard lock(impl_->publish_mu);
  return impl_->result;
}

std::vector<Error> VariantRun::problems() const {
  std::lock_guard lock(impl_->publish_mu);
  return impl_->problems;
}

void VariantRun::wait() {
  std::lock_guard lock(impl_->worker_mu);
  if (impl_->worker.joinable()) impl_->worker.join();
}

}  // namespace skillscope::replay
