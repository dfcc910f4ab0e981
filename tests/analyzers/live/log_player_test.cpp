#include "analyzers/live/log_player.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/analyzers/live/live_test_util.h"
#include "tests/support/log_builder.h"
#include "tests/support/temp_dir.h"

namespace skillscope::live {
namespace {

using log::MessageType;

struct Sent {
  Stream stream;
  std::string bytes;
};

SendFn collect(std::vector<Sent>& out) {
  return [&out](Stream s, std::span<const std::uint8_t> b) {
    out.push_back({s, std::string(b.begin(), b.end())});
    return Status::Ok();
  };
}

// Records 0.1 s apart: vision, referee, tracker, a blank record, vision.
std::string small_log(const testing::TempDir& dir, std::int64_t t0 = 1'000'000'000'000) {
  testing::LogBuilder b;
  b.record(t0, static_cast<std::int32_t>(MessageType::kVision2014), "v1")
      .record(t0 + 100'000'000, static_cast<std::int32_t>(MessageType::kRefbox2013), "r1")
      .record(t0 + 200'000'000, static_cast<std::int32_t>(MessageType::kVisionTracker2020), "t1")
      .record(t0 + 300'000'000, static_cast<std::int32_t>(MessageType::kBlank), "")
      .record(t0 + 400'000'000, static_cast<std::int32_t>(MessageType::kVision2010), "v2");
  return b.write(dir.file("small.log"));
}

TEST(LogPlayer, SendsEveryRecordOnItsFeedInOrder) {
  testing::TempDir dir;
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  ASSERT_TRUE(LogPlayer::play(small_log(dir), {1e6}, collect(sent), stop, stats));
  ASSERT_EQ(sent.size(), 4u);
  EXPECT_EQ(sent[0].stream, Stream::kVision);
  EXPECT_EQ(sent[0].bytes, "v1");
  EXPECT_EQ(sent[1].stream, Stream::kReferee);
  EXPECT_EQ(sent[2].stream, Stream::kTracker);
  EXPECT_EQ(sent[3].bytes, "v2");
  EXPECT_EQ(stats.sent, 4u);
  EXPECT_EQ(stats.skipped, 1u);  // the blank record
}

TEST(LogPlayer, KeepsTheRecordedPaceScaledBySpeed) {
  testing::TempDir dir;
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(LogPlayer::play(small_log(dir), {4.0}, collect(sent), stop, stats));
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(took, 0.1 - 1e-3);  // 0.4 s of log at four times its pace
  EXPECT_LT(took, 2.0);
}

TEST(LogPlayer, FromSkipsTheRecordsBeforeIt) {
  testing::TempDir dir;
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  ASSERT_TRUE(LogPlayer::play(small_log(dir), {1e6, 0.15}, collect(sent), stop, stats));
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].bytes, "t1");
}

TEST(LogPlayer, LoopPlaysTheLogAgain) {
  testing::TempDir dir;
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  ASSERT_TRUE(LogPlayer::play(small_log(dir), {1e6, 0, true, 3}, collect(sent), stop, stats));
  EXPECT_EQ(sent.size(), 12u);
  EXPECT_EQ(stats.plays, 3u);
}

TEST(LogPlayer, StopFromAnotherThreadEndsAWaitAtOnce) {
  testing::TempDir dir;
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  // At a thousandth of its pace the second record is 100 s away; the stop ends the wait.
  std::thread stopper;
  const auto send = [&](Stream s, std::span<const std::uint8_t> b) {
    sent.push_back({s, std::string(b.begin(), b.end())});
    if (!stopper.joinable()) stopper = std::thread([&] { stop.stop(); });
    return Status::Ok();
  };
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(LogPlayer::play(small_log(dir), {1e-3}, send, stop, stats));
  stopper.join();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(sent.size(), 1u);
}

TEST(LogPlayer, RecordJumpingBackInTimeIsSentAtOnceAndThePaceRestartsFromIt) {
  testing::TempDir dir;
  testing::LogBuilder b;
  const std::int64_t t0 = 100'000'000'000'000;
  const auto vision = static_cast<std::int32_t>(MessageType::kVision2014);
  b.record(t0, vision, "a").record(t0 + 50'000'000, vision, "b");
  b.record(t0 - 60'000'000'000, vision, "c").record(t0 - 60'000'000'000 + 50'000'000, vision, "d");
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(LogPlayer::play(b.write(dir.file("jump.log")), {1.0}, collect(sent), stop, stats));
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(sent.size(), 4u);
  EXPECT_LT(took, 2.0);  // not the minute between the segments
}

TEST(LogPlayer, SpeedThatIsNotPositiveIsAUsageError) {
  testing::TempDir dir;
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  const auto s = LogPlayer::play(small_log(dir), {0.0}, collect(sent), stop, stats);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
}

TEST(LogPlayer, MissingLogIsAnErrorNamingIt) {
  std::vector<Sent> sent;
  PlayStop stop;
  PlayStats stats;
  const auto s = LogPlayer::play("/nonexistent.log", {1.0}, collect(sent), stop, stats);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().to_string().find("/nonexistent.log"), std::string::npos);
}

}  // namespace
}  // namespace skillscope::live
