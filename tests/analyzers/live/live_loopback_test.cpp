// The live loop over real sockets: unicast to 127.0.0.1 only, ports the system picks.
#include <gtest/gtest.h>

#include <thread>

#include "analyzers/live/live_loop.h"
#include "analyzers/live/log_player.h"
#include "core/net/udp_sender.h"
#include "tests/analyzers/live/live_test_util.h"
#include "tests/support/temp_dir.h"

namespace skillscope::live {
namespace {

const std::string kSample = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";

struct Loopback {
  net::UdpReceiver receiver;
  net::UdpSender sender;
};

Loopback open_loopback() {
  const std::vector<net::Endpoint> any(3, net::Endpoint{"127.0.0.1", 0});
  auto receiver = net::UdpReceiver::open(any);
  EXPECT_TRUE(receiver) << receiver.error().to_string();
  std::vector<net::Endpoint> targets;
  for (std::size_t i = 0; i < 3; ++i) targets.push_back({"127.0.0.1", receiver->local_port(i)});
  auto sender = net::UdpSender::open(targets);
  EXPECT_TRUE(sender) << sender.error().to_string();
  return {std::move(receiver).value(), std::move(sender).value()};
}

LiveLoopOptions quick_loop(std::vector<std::string>& notices) {
  LiveLoopOptions o;
  o.streams = {Stream::kVision, Stream::kReferee, Stream::kTracker};
  o.listening = "127.0.0.1";
  o.silence_end = Duration::milliseconds(700);
  o.on_notice = [&notices](const std::string& n) { notices.push_back(n); };
  return o;
}

// Plays `options` of the sample log into the loop and returns the live analysis.
analyzers::LogAnalysis play_into_live(const std::string& record, const PlayOptions& play,
                                      std::uint64_t& sent) {
  auto net = open_loopback();
  LiveOptions o;
  o.analysis = testing::default_analysis_options();
  o.record_path = record;
  auto session = LiveSession::start(o);
  EXPECT_TRUE(session);
  std::thread player([&] {
    PlayStop stop;
    PlayStats stats;
    EXPECT_TRUE(LogPlayer::play(
        kSample, play,
        [&](Stream s, std::span<const std::uint8_t> b) {
          return net.sender.send(static_cast<std::size_t>(s), b);
        },
        stop, stats));
    sent = stats.sent;
  });
  std::vector<std::string> notices;
  const auto ended = run_live(net.receiver, *session, quick_loop(notices));
  player.join();
  EXPECT_EQ(ended.end, LiveEnd::kSilent);
  auto result = session->finish();
  EXPECT_TRUE(result);
  return std::move(result).value();
}

// The packets of one feed keep their order; the feeds are separate sockets, and between
// them the order of arrival is the network's (as it is for a recorder at a field).
std::vector<std::vector<std::vector<std::uint8_t>>> per_feed(
    const std::vector<testing::LoggedRecord>& records) {
  std::vector<std::vector<std::vector<std::uint8_t>>> out(3);
  for (const auto& r : records)
    if (auto s = stream_of(r.type)) out[static_cast<std::size_t>(*s)].push_back(r.payload);
  return out;
}

TEST(LiveOverLoopback, EveryPacketSentIsRecordedInOrderAndAnalysedAsAnalyzeOfTheRecord) {
  testing::TempDir dir;
  std::uint64_t sent = 0;
  const auto live = play_into_live(dir.file("rec.log.gz"), {40.0}, sent);
  const auto original = testing::read_records(kSample);
  const auto recorded = testing::read_records(dir.file("rec.log.gz"));
  EXPECT_EQ(sent, original.size());
  ASSERT_EQ(recorded.size(), original.size());
  EXPECT_TRUE(per_feed(recorded) == per_feed(original));
  for (std::size_t i = 1; i < recorded.size(); ++i) {
    ASSERT_GE(recorded[i].ns, recorded[i - 1].ns) << i;  // stamped on arrival
  }
  auto offline =
      analyzers::analyze_log(dir.file("rec.log.gz"), testing::default_analysis_options());
  ASSERT_TRUE(offline);
  EXPECT_GT(live.result.frames, 1000u);
  EXPECT_EQ(testing::analysis_summary(live), testing::analysis_summary(*offline));
}

TEST(LiveOverLoopback, SenderThatRestartsTheLogIsAnalysedAsItsRecordedLog) {
  testing::TempDir dir;
  std::uint64_t sent = 0;
  const auto live = play_into_live(dir.file("rec.log.gz"), {40.0, 50.0, true, 2}, sent);
  auto offline =
      analyzers::analyze_log(dir.file("rec.log.gz"), testing::default_analysis_options());
  ASSERT_TRUE(offline);
  EXPECT_EQ(testing::read_records(dir.file("rec.log.gz")).size(), sent);
  EXPECT_EQ(testing::analysis_summary(live), testing::analysis_summary(*offline));
}

TEST(LiveLoop, SilentFeedsGiveANoticeThenEndTheRunWhenAsked) {
  auto net = open_loopback();
  auto session = LiveSession::start({});
  ASSERT_TRUE(session);
  std::vector<std::string> notices;
  auto o = quick_loop(notices);
  o.silence_notice = Duration::milliseconds(200);
  o.silence_end = Duration::milliseconds(600);
  const auto ended = run_live(net.receiver, *session, o);
  EXPECT_EQ(ended.end, LiveEnd::kSilent);
  ASSERT_EQ(notices.size(), 2u);
  EXPECT_NE(notices[0].find("no packets for 0.2 s on 127.0.0.1"), std::string::npos) << notices[0];
  EXPECT_NE(notices[1].find("the run ends"), std::string::npos) << notices[1];
}

TEST(LiveLoop, StopFromAnotherThreadEndsTheRun) {
  auto net = open_loopback();
  auto session = LiveSession::start({});
  ASSERT_TRUE(session);
  std::vector<std::string> notices;
  auto o = quick_loop(notices);
  o.silence_end.reset();
  std::uint64_t statuses = 0;
  std::thread stopper;
  o.status_every = Duration::milliseconds(1);
  o.on_status = [&](const LiveStatus&) {
    if (++statuses == 3) stopper = std::thread([&net] { net.receiver.stop(); });
  };
  const auto ended = run_live(net.receiver, *session, o);
  stopper.join();
  EXPECT_EQ(ended.end, LiveEnd::kStopped);
}

}  // namespace
}  // namespace skillscope::live
