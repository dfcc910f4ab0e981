#include "analyzers/live/live_session.h"

#include <gtest/gtest.h>

#include "core/log/log_format.h"
#include "tests/analyzers/live/live_test_util.h"
#include "tests/support/log_builder.h"
#include "tests/support/messages.h"
#include "tests/support/synthetic_vision.h"
#include "tests/support/temp_dir.h"

namespace skillscope::live {
namespace {

using testing::LoggedRecord;

const std::string kSample = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";

// Feeds `records` to a session recording to `record_path`, each stamped with `ns` as given.
analyzers::LogAnalysis run_live(const std::vector<LoggedRecord>& records,
                                const std::string& record_path) {
  LiveOptions o;
  o.analysis = testing::default_analysis_options();
  o.record_path = record_path;
  auto session = LiveSession::start(o);
  EXPECT_TRUE(session) << session.error().to_string();
  for (const auto& r : records) {
    const auto stream = stream_of(r.type);
    if (!stream) continue;
    EXPECT_TRUE(session->add(*stream, Timestamp::from_ns(r.ns), r.payload));
  }
  auto result = session->finish();
  EXPECT_TRUE(result) << result.error().to_string();
  return std::move(result).value();
}

analyzers::LogAnalysis analyze(const std::string& path) {
  auto r = analyzers::analyze_log(path, testing::default_analysis_options());
  EXPECT_TRUE(r) << r.error().to_string();
  return std::move(r).value();
}

TEST(LiveSession, RunOverALogsPacketsEqualsAnalyzeOfTheRecordedLog) {
  testing::TempDir dir;
  const auto records = testing::read_records(kSample);
  ASSERT_GT(records.size(), 10000u);
  const auto live = run_live(records, dir.file("rec.log.gz"));
  const auto offline = analyze(dir.file("rec.log.gz"));
  EXPECT_GT(live.result.passes.size(), 0u);
  EXPECT_EQ(testing::analysis_summary(live), testing::analysis_summary(offline));
  EXPECT_EQ(live.log.content_hash, offline.log.content_hash);
  // Stamped with the log's own receive times, the packets give the original's analysis.
  EXPECT_EQ(testing::analysis_summary(live), testing::analysis_summary(analyze(kSample)));
}

TEST(LiveSession, RecordedLogHoldsEveryPacketInArrivalOrder) {
  testing::TempDir dir;
  const auto records = testing::read_records(kSample);
  run_live(records, dir.file("rec.log"));
  const auto recorded = testing::read_records(dir.file("rec.log"));
  ASSERT_EQ(recorded.size(), records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    ASSERT_EQ(recorded[i].ns, records[i].ns) << i;
    ASSERT_EQ(recorded[i].type, records[i].type) << i;
    ASSERT_EQ(recorded[i].payload, records[i].payload) << i;
  }
}

TEST(LiveSession, FivePercentLossAndReorderingAreAnalysedAsTheirRecordedLogIs) {
  testing::TempDir dir;
  const auto records = testing::read_records(kSample);
  testing::Rng rng(5);
  std::vector<LoggedRecord> arrived;
  for (const auto& r : records)
    if (rng.uniform() >= 0.05) arrived.push_back(r);
  // Neighbours swapped now and then; the receive stamps stay in arrival order.
  for (std::size_t i = 1; i < arrived.size(); ++i) {
    if (rng.uniform() < 0.05) {
      std::swap(arrived[i - 1].payload, arrived[i].payload);
      std::swap(arrived[i - 1].type, arrived[i].type);
    }
  }
  const auto live = run_live(arrived, dir.file("rec.log.gz"));
  EXPECT_GT(live.result.frames, 0u);
  EXPECT_EQ(testing::analysis_summary(live),
            testing::analysis_summary(analyze(dir.file("rec.log.gz"))));
}

TEST(LiveSession, SenderRestartingIsAnalysedAsItsRecordedLog) {
  testing::TempDir dir;
  const auto records = testing::read_records(kSample);
  // The sender starts the log again after 20 s: the messages' own clocks go back, the
  // receive stamps go on.
  std::vector<LoggedRecord> arrived;
  const std::int64_t t0 = records.front().ns;
  for (const auto& r : records)
    if (r.ns - t0 < 20'000'000'000) arrived.push_back(r);
  const std::int64_t restart = arrived.back().ns + 1'000'000;
  for (const auto& r : records) {
    if (r.ns - t0 >= 10'000'000'000) break;
    arrived.push_back(r);
    arrived.back().ns = restart + (r.ns - t0);
  }
  const auto live = run_live(arrived, dir.file("rec.log.gz"));
  EXPECT_EQ(testing::analysis_summary(live),
            testing::analysis_summary(analyze(dir.file("rec.log.gz"))));
}

TEST(LiveSession, ReceiveClockSteppedBackStartsANewSegmentAsTheLogReaderDoes) {
  testing::TempDir dir;
  const auto records = testing::read_records(kSample);
  std::vector<LoggedRecord> arrived;
  const std::int64_t t0 = records.front().ns;
  for (const auto& r : records) {
    if (r.ns - t0 >= 30'000'000'000) break;
    arrived.push_back(r);
  }
  // The receiver's clock set back 20 s (still after the first record), the log again.
  for (const auto& r : records) {
    if (r.ns - t0 >= 15'000'000'000) break;
    arrived.push_back(r);
    arrived.back().ns += 10'000'000'000;
  }
  const auto live = run_live(arrived, dir.file("rec.log.gz"));
  const auto offline = analyze(dir.file("rec.log.gz"));
  EXPECT_EQ(live.result.segments, 2u);
  EXPECT_EQ(testing::analysis_summary(live), testing::analysis_summary(offline));
}

TEST(LiveSession, UndecodablePacketIsCountedAndReportedWithoutEndingTheRun) {
  testing::TempDir dir;
  std::vector<Error> problems;
  LiveOptions o;
  o.analysis = testing::default_analysis_options();
  o.analysis.world.on_problem = [&](const Error& e) { problems.push_back(e); };
  o.record_path = dir.file("rec.log");
  auto session = LiveSession::start(o);
  ASSERT_TRUE(session);
  const auto records = testing::read_records(kSample);
  const std::vector<std::uint8_t> garbage = {0xff, 0xff, 0xff, 0x07, 0x01};
  for (std::size_t i = 0; i < 2000; ++i) {
    const auto at = Timestamp::from_ns(records[i].ns);
    if (i == 1000) {
      ASSERT_TRUE(session->add(Stream::kVision, at, garbage));
    }
    if (auto s = stream_of(records[i].type)) {
      ASSERT_TRUE(session->add(*s, at, records[i].payload));
    }
  }
  EXPECT_EQ(session->status().undecodable, 1u);
  EXPECT_EQ(session->status().packets, 2001u);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].source, dir.file("rec.log"));
  EXPECT_TRUE(problems[0].offset.has_value());  // where it lies in the recorded log
  EXPECT_GT(session->status().frames, 400u);
  EXPECT_TRUE(session->finish());
}

TEST(LiveSession, SnapshotLeavesTheRunAsIfNoneWasTaken) {
  testing::TempDir dir;
  const auto records = testing::read_records(kSample);
  LiveOptions o;
  o.analysis = testing::default_analysis_options();
  o.record_path = dir.file("rec.log.gz");
  auto session = LiveSession::start(o);
  ASSERT_TRUE(session);
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (i == records.size() / 2) {
      auto half = session->snapshot();
      ASSERT_TRUE(half);
      EXPECT_FALSE(half->log.content_hash.empty());
      EXPECT_GT(half->result.frames, 0u);
    }
    if (auto s = stream_of(records[i].type)) {
      ASSERT_TRUE(session->add(*s, Timestamp::from_ns(records[i].ns), records[i].payload));
    }
  }
  auto live = session->finish();
  ASSERT_TRUE(live);
  EXPECT_EQ(testing::analysis_summary(*live),
            testing::analysis_summary(analyze(dir.file("rec.log.gz"))));
}

TEST(LiveSession, HalfTimeIsSignalledOnceAtTheBreak) {
  LiveOptions o;
  o.analysis = testing::default_analysis_options();
  auto session = LiveSession::start(o);
  ASSERT_TRUE(session);
  auto add = [&](Stream s, std::int64_t ns, const google::protobuf::MessageLite& m) {
    const auto bytes = m.SerializeAsString();
    ASSERT_TRUE(session->add(s, Timestamp::from_ns(ns),
                             {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}));
  };
  const std::int64_t t0 = 1'700'000'000'000'000'000;
  add(Stream::kVision, t0, testing::make_geometry());
  int half_times = 0;
  for (int i = 0; i < 120; ++i) {
    const std::int64_t ns = t0 + (i + 1) * 16'666'667;
    const auto stage = i < 60 ? Referee::NORMAL_FIRST_HALF : Referee::NORMAL_HALF_TIME;
    if (i % 10 == 0)
      add(Stream::kReferee, ns,
          testing::make_referee(static_cast<std::uint64_t>(ns / 1000), stage, Referee::HALT, 1));
    add(Stream::kVision, ns,
        testing::make_vision(
            testing::make_detection_frame(0, i, 1.0 + i / 60.0, {{0, 0}}, {{1, -500, 0, 0}})));
    if (session->take_half_time()) ++half_times;
  }
  EXPECT_EQ(half_times, 1);
  EXPECT_EQ(session->status().stage, "NORMAL_HALF_TIME");
}

TEST(LiveSession, RecordFileThatCannotBeCreatedIsAnErrorNamingIt) {
  LiveOptions o;
  o.record_path = "/nonexistent-folder/rec.log.gz";
  auto session = LiveSession::start(o);
  ASSERT_FALSE(session);
  EXPECT_NE(session.error().to_string().find("/nonexistent-folder/rec.log.gz"), std::string::npos);
}

TEST(LiveStatusLine, TeamLineShowsCarrierThreatChoicePassesAndTable1) {
  TeamLive t;
  t.color = "blue";
  t.name = "ER-Force";
  t.carrier = 3;
  t.holds = true;
  t.threat = true;
  t.d_t = 0.25;
  t.choice = skills::Skill::kDribbleRotate;
  t.stats.figures.possession_s = 12.34;
  t.stats.figures.passes = 4;
  t.stats.figures.passes_completed = 3;
  t.stats.figures.interceptions = 1;
  t.stats.skills = {{"K", 1, 2, 0, 0, 0}};
  EXPECT_EQ(format_team_line(t),
            "blue ER-Force: possession 12.3 s, ball #3 holds, threat (d_T 0.25 s), SDA DR | "
            "passes 4: 3 completed, "
            "1 intercepted | Table 1 K 1/2");
}

}  // namespace
}  // namespace skillscope::live
