// live::LiveFeed as the replay engine's frame feed: over loopback, its frames are those a
// log reader makes of the log it recorded; end() hands out what is left, stop() ends a
// wait at once; a port in use is an error naming it.
#include "analyzers/live/live_feed.h"

#include <gtest/gtest.h>

#include <thread>

#include "analyzers/live/log_player.h"
#include "core/net/udp_sender.h"
#include "core/world/world_stream.h"
#include "tests/analyzers/live/live_test_util.h"
#include "tests/support/temp_dir.h"

namespace skillscope::live {
namespace {

const std::string kSample = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";

LiveFeedOptions loopback(const std::string& record) {
  LiveFeedOptions o;
  o.endpoints.assign(3, net::Endpoint{"127.0.0.1", 0});
  o.live.analysis = testing::default_analysis_options();
  o.live.analysis.skills.reset();
  o.live.record_path = record;
  return o;
}

std::uint64_t play_onto(const LiveFeed& feed, double from_s) {
  std::vector<net::Endpoint> targets;
  for (std::size_t i = 0; i < 3; ++i) targets.push_back({"127.0.0.1", feed.local_port(i)});
  auto sender = net::UdpSender::open(targets);
  EXPECT_TRUE(sender);
  PlayStop stop;
  PlayStats stats;
  PlayOptions play;
  play.speed = 20;
  play.from_s = from_s;
  EXPECT_TRUE(LogPlayer::play(
      kSample, play,
      [&](Stream s, std::span<const std::uint8_t> b) {
        return sender->send(static_cast<std::size_t>(s), b);
      },
      stop, stats));
  return stats.sent;
}

TEST(LiveFeed, FramesAreThoseOfTheRecordedLogAndEndHandsOutTheRest) {
  testing::TempDir dir;
  const std::string record = dir.file("feed.log");
  auto feed = LiveFeed::open(loopback(record));
  ASSERT_TRUE(feed) << feed.error().to_string();
  const std::uint64_t sent = play_onto(**feed, 50.0);
  ASSERT_GT(sent, 100u);
  for (int i = 0; i < 500 && (*feed)->state().status.packets < sent; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ((*feed)->state().status.packets, sent);
  (*feed)->end();
  std::vector<world::WorldFrame> frames;
  world::WorldFrame f;
  while ((*feed)->next(f)) frames.push_back(f);
  EXPECT_TRUE((*feed)->state().ended);
  EXPECT_TRUE((*feed)->complete());

  auto stream = world::WorldStream::open(record, testing::default_analysis_options().world);
  ASSERT_TRUE(stream) << stream.error().to_string();
  std::size_t n = 0;
  while (stream->next(f)) {
    ASSERT_LT(n, frames.size());
    EXPECT_EQ(f.index, frames[n].index);
    EXPECT_EQ(f.time, frames[n].time);
    EXPECT_EQ(f.robots.size(), frames[n].robots.size());
    ++n;
  }
  EXPECT_EQ(n, frames.size());
  EXPECT_EQ((*feed)->first_record_time(), stream->first_record_time());
}

// --db in the GUI's live mode: the run is handed to the store at the end, with what the
// analyzers found in it (a failing store is reported in the state, the run is not lost).
TEST(LiveFeed, TheRunGoesToTheStoreAtTheEndAndAFailingStoreIsReported) {
  for (const bool fail : {false, true}) {
    testing::TempDir dir;
    const std::string record = dir.file("feed.log");
    LiveFeedOptions o = loopback(record);
    int calls = 0;
    std::size_t episodes = 0;
    std::string path;
    o.store = [&](const analyzers::LogAnalysis& la) -> Status {
      ++calls;
      episodes = la.result.episodes.size();
      path = la.log.path;
      if (fail) return Error{"db", std::nullopt, "disk full"};
      return Status::Ok();
    };
    auto feed = LiveFeed::open(std::move(o));
    ASSERT_TRUE(feed) << feed.error().to_string();
    const std::uint64_t sent = play_onto(**feed, 40.0);
    for (int i = 0; i < 500 && (*feed)->state().status.packets < sent; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    (*feed)->end();
    (*feed)->wait_ended();
    EXPECT_EQ(calls, 1);
    EXPECT_GT(episodes, 0u);
    EXPECT_EQ(path, record);
    const auto state = (*feed)->state();
    EXPECT_EQ(state.stored, fail ? 0u : 1u);
    EXPECT_EQ(state.store_error.has_value(), fail);
  }
}

TEST(LiveFeed, StopEndsAWaitingNextAtOnce) {
  auto feed = LiveFeed::open(loopback({}));
  ASSERT_TRUE(feed);
  bool got = true;
  std::thread reader([&] {
    world::WorldFrame f;
    got = (*feed)->next(f);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  (*feed)->stop();
  reader.join();
  EXPECT_FALSE(got);
  (*feed)->wait_ended();
  EXPECT_TRUE((*feed)->state().ended);
}

TEST(LiveFeed, PortInUseIsAnErrorNamingTheAddress) {
  auto first = LiveFeed::open(loopback({}));
  ASSERT_TRUE(first);
  auto o = loopback({});
  o.endpoints[1].port = (*first)->local_port(1);
  auto second = LiveFeed::open(o);
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().to_string().find("address in use"), std::string::npos)
      << second.error().to_string();
}

}  // namespace
}  // namespace skillscope::live
