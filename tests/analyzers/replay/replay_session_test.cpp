// The replay engine against a linear pass: frames, decisions and events equal the CLI's.
#include "analyzers/replay/replay_session.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "analyzers/log_analysis.h"
#include "analyzers/store/run_writer.h"
#include "core/log/log_reader.h"
#include "core/skills/decision_run.h"
#include "core/world/world_stream.h"
#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/log_builder.h"
#include "tests/support/temp_dir.h"

namespace skillscope::replay {
namespace {

using testing::default_options;
using testing::linear_pass;
using testing::same_frame;
using testing::sample_log;

std::unique_ptr<ReplaySession> open_and_run(const std::string& path,
                                            ReplayOptions o = default_options()) {
  auto s = ReplaySession::open(path, std::move(o));
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().to_string());
  if (!s) return nullptr;
  (*s)->start();
  (*s)->wait();
  return std::move(s.value());
}

// The frame a linear pass shows at t: the last whose receive time is at or before it.
std::size_t linear_index_at(const std::vector<world::WorldFrame>& frames, Timestamp t) {
  std::size_t best = 0;
  Timestamp running = frames.front().time;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    running = std::max(running, frames[i].time);
    if (running <= t) best = i;
  }
  return best;
}

TEST(ReplaySession, RandomSeeksForwardAndBackGiveTheFramesOfALinearPass) {
  Timestamp origin;
  const auto linear = linear_pass(sample_log(), &origin);
  ASSERT_GT(linear.size(), 1000u);
  auto s = open_and_run(sample_log());
  ASSERT_TRUE(s);
  ASSERT_EQ(s->frame_count(), linear.size());
  EXPECT_TRUE(s->complete());
  const double end = (linear.back().time - origin).to_seconds();
  std::mt19937_64 rng(7);
  world::WorldFrame got;
  for (int k = 0; k < 400; ++k) {
    const double t = static_cast<double>(rng() % 1'000'000) / 1'000'000.0 * (end + 1.0) - 0.5;
    const auto i = s->index_at(t);
    ASSERT_TRUE(i);
    ASSERT_EQ(*i, linear_index_at(linear, origin + Duration::seconds(t))) << "t = " << t;
    ASSERT_TRUE(s->frame(*i, got));
    ASSERT_TRUE(same_frame(got, linear[*i])) << "seek " << k << " to " << t;
  }
}

TEST(ReplaySession, FramesReadWhileIndexingEqualTheLinearPass) {
  const auto linear = linear_pass(sample_log());
  auto opened = ReplaySession::open(sample_log(), default_options());
  ASSERT_TRUE(opened.ok());
  auto& s = **opened;
  s.start();
  ASSERT_TRUE(s.wait_first_frame());
  world::WorldFrame got;
  std::mt19937_64 rng(3);
  int checked = 0;
  while (!s.progress().frames_done || checked < 200) {
    const std::size_t n = s.frame_count();
    const std::size_t i = rng() % n;
    ASSERT_TRUE(s.frame(i, got));
    ASSERT_TRUE(same_frame(got, linear[i]));
    ++checked;
    if (checked > 100000) break;
  }
  s.wait();
}

TEST(ReplaySession, DecisionsEqualARunOfTheDecisionsEngine) {
  const ReplayOptions o = default_options();
  auto stream = world::WorldStream::open(sample_log(), world::WorldOptions{});
  ASSERT_TRUE(stream.ok());
  world::WorldStream& ws = *stream;
  skills::DecisionRunOptions opt;  // what `skillscope decisions` passes, one job
  opt.origin = [&ws](const world::WorldFrame& first) {
    return ws.first_record_time().value_or(first.time);
  };
  std::vector<skills::DecisionRow> expected;
  const skills::PlannerTargets targets;
  skills::run_decisions([&ws](world::WorldFrame& out) { return ws.next(out); }, targets, o.skills,
                        opt, [&](const skills::DecisionRow& r) { expected.push_back(r); });
  ASSERT_GT(expected.size(), 100u);
  auto s = open_and_run(sample_log(), o);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->decision_count(), expected.size());
  std::optional<std::uint64_t> previous;
  for (const auto& e : expected) {
    // decision() gives a frame's first row (both teams may have a carrier).
    if (previous == e.frame_index) continue;
    previous = e.frame_index;
    const auto got = s->decision(e.frame_index);
    ASSERT_TRUE(got) << "frame " << e.frame_index;
    EXPECT_EQ(got->time, e.time);
    EXPECT_EQ(got->t_rel, e.t_rel);
    EXPECT_EQ(got->team, e.team);
    EXPECT_EQ(got->robot, e.robot);
    EXPECT_EQ(got->decision.skill, e.decision.skill);
    EXPECT_EQ(got->decision.branch, e.decision.branch);
    EXPECT_EQ(got->decision.target.point, e.decision.target.point);
    EXPECT_EQ(got->decision.evaluation.e, e.decision.evaluation.e);
    EXPECT_EQ(got->decision.threat.d_rho, e.decision.threat.d_rho);
    EXPECT_EQ(got->command.target_location, e.command.target_location);
    EXPECT_EQ(got->command.target_angle, e.command.target_angle);
    EXPECT_EQ(got->command.kick_speed, e.command.kick_speed);
    ASSERT_EQ(got->command.path.size(), e.command.path.size()) << "frame " << e.frame_index;
    for (std::size_t k = 0; k < e.command.path.size(); ++k)
      EXPECT_EQ(got->command.path[k], e.command.path[k]);
  }
}

TEST(ReplaySession, EventsEqualThoseOfAnalyzeLog) {
  const ReplayOptions o = default_options();
  analyzers::LogAnalysisOptions ao;
  ao.config = o.analyzers;
  ao.skills = o.skills;
  auto expected = analyzers::analyze_log(sample_log(), ao);
  ASSERT_TRUE(expected.ok());
  auto s = open_and_run(sample_log(), o);
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->progress().all_done());
  const auto got = s->analysis();
  ASSERT_EQ(got->result.kicks.size(), expected->result.kicks.size());
  ASSERT_EQ(got->result.passes.size(), expected->result.passes.size());
  ASSERT_EQ(got->result.episodes.size(), expected->result.episodes.size());
  ASSERT_EQ(got->threats.size(), expected->threats.size());
  for (std::size_t i = 0; i < got->result.passes.size(); ++i) {
    EXPECT_EQ(got->result.passes[i].kick.time, expected->result.passes[i].kick.time);
    EXPECT_EQ(got->result.passes[i].outcome, expected->result.passes[i].outcome);
  }
  for (std::size_t i = 0; i < got->result.episodes.size(); ++i) {
    EXPECT_EQ(got->result.episodes[i].start, expected->result.episodes[i].start);
    EXPECT_EQ(got->result.episodes[i].observed, expected->result.episodes[i].observed);
    EXPECT_EQ(got->result.episodes[i].sda_skill, expected->result.episodes[i].sda_skill);
  }
  // Every lane has something to show on a match.
  const auto lanes = s->lanes();
  for (auto k : {LaneKind::kPossession, LaneKind::kSdaYellow, LaneKind::kSdaBlue,
                 LaneKind::kEpisodes, LaneKind::kKicks, LaneKind::kReferee}) {
    const auto& lane = lanes->lane(k);
    EXPECT_FALSE(lane.spans.empty() && lane.marks.empty()) << lane_name(k);
  }
}

// A log whose first records are the sample's and which then breaks off inside a record.
std::string damaged_copy(const testing::TempDir& dir, std::size_t records) {
  auto reader = log::LogReader::open(sample_log());
  EXPECT_TRUE(reader.ok());
  testing::LogBuilder b;
  std::int64_t last = 0;
  for (std::size_t i = 0; i < records; ++i) {
    auto r = reader->next();
    if (!r) break;
    b.record(r->timestamp.ns(), r->type,
             std::string_view(reinterpret_cast<const char*>(r->payload.data()), r->payload.size()));
    last = r->timestamp.ns();
  }
  b.record_header(last + 1, 2, 5000).raw("only a few bytes");
  return b.write(dir.file("damaged.log"));
}

TEST(ReplaySession, DamagedLogOpensUpToItsFaultWithTheProblemReported) {
  testing::TempDir dir;
  const std::string path = damaged_copy(dir, 3000);
  auto s = open_and_run(path);
  ASSERT_TRUE(s);
  EXPECT_GT(s->frame_count(), 100u);
  EXPECT_FALSE(s->complete());
  ASSERT_FALSE(s->problems().empty());
  EXPECT_NE(s->problems().back().to_string().find("damaged.log"), std::string::npos);
  EXPECT_TRUE(s->progress().all_done());
}

TEST(ReplaySession, MissingFileFailsToOpenNamingIt) {
  auto s = ReplaySession::open("/nonexistent/x.log", default_options());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().to_string().find("/nonexistent/x.log"), std::string::npos);
}

TEST(ReplaySession, ForeignFileFailsToOpen) {
  testing::TempDir dir;
  testing::write_file(dir.file("notes.txt"), "this is not an SSL log at all, just some text\n");
  EXPECT_FALSE(ReplaySession::open(dir.file("notes.txt"), default_options()).ok());
}

using Clock = std::chrono::steady_clock;

TEST(ReplaySession, StoppingWhileIndexingEndsTheWorkersEarly) {
  const auto linear = linear_pass(sample_log());
  auto opened = ReplaySession::open(sample_log(), default_options());
  ASSERT_TRUE(opened.ok());
  auto& s = **opened;
  s.start();
  ASSERT_TRUE(s.wait_first_frame());
  const auto t0 = Clock::now();
  s.stop();
  s.wait();
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(5));
  EXPECT_GT(s.frame_count(), 0u);
  EXPECT_LT(s.frame_count(), linear.size());
  EXPECT_FALSE(s.progress().frames_done && s.frame_count() == linear.size());
  // What was read stays readable.
  world::WorldFrame got;
  ASSERT_TRUE(s.frame(0, got));
  EXPECT_TRUE(same_frame(got, linear[0]));
}

TEST(ReplaySession, DestroyingWhileIndexingStopsTheWorkersWithinABound) {
  auto s = ReplaySession::open(sample_log(), default_options());
  ASSERT_TRUE(s.ok());
  (*s)->start();
  ASSERT_TRUE((*s)->wait_first_frame());
  const auto t0 = Clock::now();
  s.value().reset();  // joins without waiting for the whole log
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(5));
}

TEST(ReplaySession, WaitForTheFirstFrameEndsWhenItsStopTokenIsRequested) {
  auto s = ReplaySession::open(sample_log(), default_options());
  ASSERT_TRUE(s.ok());  // never started: no frame comes
  std::stop_source stop;
  std::atomic<int> got{-1};
  std::thread waiter([&] { got = (*s)->wait_first_frame(stop.get_token()) ? 1 : 0; });
  EXPECT_EQ(got, -1);  // still waiting
  const auto t0 = Clock::now();
  stop.request_stop();
  waiter.join();
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(2));
  EXPECT_EQ(got, 0);
}

TEST(ReplaySession, StopEndsEveryWaitOnTheSession) {
  auto s = ReplaySession::open(sample_log(), default_options());
  ASSERT_TRUE(s.ok());
  std::atomic<int> ended{0};
  std::thread first([&] { ended += (*s)->wait_first_frame() ? 100 : 1; });
  std::thread decisions([&] { ended += (*s)->wait_decisions() ? 100 : 1; });
  const auto t0 = Clock::now();
  (*s)->stop();
  first.join();
  decisions.join();
  EXPECT_LT(Clock::now() - t0, std::chrono::seconds(2));
  EXPECT_EQ(ended, 2);                // both woken, neither with what it waited for
  EXPECT_FALSE((*s)->wait_frame(0));  // and a wait after the stop returns at once
}

TEST(ReplaySession, WaitsEndWithTheAnswerOnceTheWorkersFinish) {
  auto s = open_and_run(sample_log());
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->wait_first_frame());
  EXPECT_TRUE(s->wait_frame(s->frame_count() - 1));
  EXPECT_FALSE(s->wait_frame(s->frame_count()));  // past the end: indexing is over
  EXPECT_TRUE(s->wait_decisions());
}

// ReplaySession reads memory_bytes() (ChunkedStore::bytes) while its workers append; run
// under ThreadSanitizer this is where a spare chunk written outside the lock shows.
TEST(ReplaySession, MemoryBytesMayBeReadWhileTheWorkersAppend) {
  auto opened = ReplaySession::open(sample_log(), default_options());
  ASSERT_TRUE(opened.ok());
  auto& s = **opened;
  s.start();
  std::size_t last = 0;
  while (!s.progress().all_done()) {
    const std::size_t n = s.memory_bytes();
    EXPECT_GE(n, last);  // chunks are only ever added
    last = n;
    std::this_thread::yield();
  }
  s.wait();
  EXPECT_GT(s.memory_bytes(), 0u);
}

}  // namespace
}  // namespace skillscope::replay

namespace skillscope::replay {
namespace {

// The sample log analysed and stored as `analyze --db` stores it.
std::string stored_sample(const testing::TempDir& dir, const ReplayOptions& o,
                          analyzers::LogAnalysis* out) {
  analyzers::LogAnalysisOptions ao;
  ao.config = o.analyzers;
  ao.skills = o.skills;
  auto a = analyzers::analyze_log(testing::sample_log(), ao);
  EXPECT_TRUE(a.ok());
  const std::string path = dir.file("analysis.db");
  auto db = analyzers::store::Database::open(path);
  EXPECT_TRUE(db.ok());
  EXPECT_TRUE(analyzers::store::write_run(*db, a->log,
                                          analyzers::store::RunRecord{o.config_hash, "test"},
                                          a->result, a->threats)
                  .ok());
  *out = std::move(*a);
  return path;
}

TEST(ReplaySession, EventsComeFromTheDatabaseWhenItHoldsTheLogsRun) {
  testing::TempDir dir;
  ReplayOptions o = testing::default_options();
  analyzers::LogAnalysis expected;
  o.database = stored_sample(dir, o, &expected);
  auto s = open_and_run(testing::sample_log(), o);
  ASSERT_TRUE(s);
  EXPECT_NE(s->events_source().find("analysis.db"), std::string::npos);
  const auto got = s->analysis();
  ASSERT_EQ(got->result.passes.size(), expected.result.passes.size());
  ASSERT_EQ(got->result.episodes.size(), expected.result.episodes.size());
  ASSERT_EQ(got->threats.size(), expected.threats.size());
  ASSERT_EQ(got->result.possession_changes.size(), expected.result.possession_changes.size());
  for (std::size_t i = 0; i < expected.result.passes.size(); ++i) {
    const auto &g = got->result.passes[i], &e = expected.result.passes[i];
    EXPECT_EQ(g.kick.time, e.kick.time);
    EXPECT_EQ(g.kick.kicker, e.kick.kicker);
    EXPECT_EQ(g.outcome, e.outcome);
    EXPECT_EQ(g.receiver, e.receiver);
    EXPECT_EQ(g.end_position, e.end_position);
  }
  for (std::size_t i = 0; i < expected.result.episodes.size(); ++i) {
    const auto &g = got->result.episodes[i], &e = expected.result.episodes[i];
    EXPECT_EQ(g.start, e.start);
    EXPECT_EQ(g.observed, e.observed);
    EXPECT_EQ(g.end_reason, e.end_reason);
    EXPECT_EQ(g.sda_skill, e.sda_skill);
    EXPECT_EQ(g.threat_at_start, e.threat_at_start);
  }
}

TEST(ReplaySession, ADatabaseWithoutTheRunFallsBackToTheAnalyzersAndSaysSo) {
  testing::TempDir dir;
  ReplayOptions stored_with = testing::default_options();
  analyzers::LogAnalysis expected;
  ReplayOptions o = testing::default_options();
  o.database = stored_sample(dir, stored_with, &expected);
  o.config_hash = "0000000000000000";  // another variant than the stored one
  auto s = open_and_run(testing::sample_log(), o);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->events_source(), "analyzers");
  EXPECT_EQ(s->analysis()->result.passes.size(), expected.result.passes.size());
  ASSERT_FALSE(s->problems().empty());
  EXPECT_NE(s->problems().front().to_string().find("holds no run of this log"), std::string::npos);
}

TEST(ReplaySession, StoppingDuringTheDatabaseLookupEndsEveryWorker) {
  testing::TempDir dir;
  ReplayOptions o = testing::default_options();
  analyzers::LogAnalysis expected;
  o.database = stored_sample(dir, o, &expected);
  auto opened = ReplaySession::open(testing::sample_log(), o);
  ASSERT_TRUE(opened.ok());
  auto& s = **opened;
  s.start();
  const auto t0 = std::chrono::steady_clock::now();
  s.stop();
  s.wait();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_FALSE(s.progress().looking_up);
}

TEST(ReplaySession, TheLookupIsOverOnceTheEventsComeFromTheDatabase) {
  testing::TempDir dir;
  ReplayOptions o = testing::default_options();
  analyzers::LogAnalysis expected;
  o.database = stored_sample(dir, o, &expected);
  auto s = open_and_run(testing::sample_log(), o);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->progress().looking_up);
  EXPECT_DOUBLE_EQ(s->progress().lookup_fraction, 1.0);  // the whole file was hashed
  EXPECT_NE(s->events_source().find("analysis.db"), std::string::npos);
}

TEST(ReplaySession, AMissingDatabaseIsReportedAndNotCreated) {
  testing::TempDir dir;
  ReplayOptions o = testing::default_options();
  o.database = dir.file("none.db");
  auto s = open_and_run(testing::sample_log(), o);
  ASSERT_TRUE(s);
  EXPECT_FALSE(std::filesystem::exists(o.database));
  EXPECT_EQ(s->events_source(), "analyzers");
  EXPECT_NE(s->problems().front().to_string().find("no such database"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::replay
