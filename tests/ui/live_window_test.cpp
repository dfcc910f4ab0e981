// The window's live mode over loopback: a sample log played onto 127.0.0.1 by the sender
// `skillscope send` uses, the window following it, paused, scrubbed back and returned to
// live while the feed goes on being recorded; and the feeds' bad cases.
#include <gtest/gtest.h>

#include <QAction>
#include <QTest>
#include <filesystem>
#include <thread>

#include "analyzers/live/log_player.h"
#include "core/net/udp_receiver.h"
#include "core/net/udp_sender.h"
#include "core/world/world_stream.h"
#include "tests/analyzers/replay/replay_test_support.h"
#include "tests/support/temp_dir.h"
#include "tests/ui/window_wait.h"
#include "ui/main_window.h"

namespace skillscope::ui {
namespace {

GuiOptions options() {
  GuiOptions o;
  o.replay = testing::default_options();
  o.dialogs = false;
  return o;
}

LiveRequest loopback(const std::string& record = {}) {
  LiveRequest r;
  r.endpoints.assign(3, net::Endpoint{"127.0.0.1", 0});  // ports the system picks
  r.record = QString::fromStdString(record);
  return r;
}

// Plays the sample log onto the window's feed from a thread of its own.
class Sender {
 public:
  Sender(const live::LiveFeed& feed, double speed) {
    std::vector<net::Endpoint> targets;
    for (std::size_t i = 0; i < 3; ++i) targets.push_back({"127.0.0.1", feed.local_port(i)});
    auto sender = net::UdpSender::open(targets);
    EXPECT_TRUE(sender) << sender.error().to_string();
    thread_ =
        std::thread([this, speed, s = std::make_shared<net::UdpSender>(std::move(sender).value())] {
          live::PlayOptions play;
          play.speed = speed;
          ok_ = live::LogPlayer::play(
                    testing::sample_log(), play,
                    [&](live::Stream st, std::span<const std::uint8_t> b) {
                      return s->send(static_cast<std::size_t>(st), b);
                    },
                    stop_, stats_)
                    .ok();
        });
  }
  ~Sender() { finish(); }
  // Stops sending and returns how many packets were sent.
  std::uint64_t finish() {
    stop_.stop();
    if (thread_.joinable()) thread_.join();
    return stats_.sent;
  }
  bool ok() const { return ok_; }

 private:
  live::PlayStop stop_;
  live::PlayStats stats_;
  bool ok_ = false;
  std::thread thread_;
};

std::uint64_t packets(MainWindow& w) { return w.live()->feed()->state().status.packets; }
std::size_t frames(MainWindow& w) { return w.host()->session()->frame_count(); }
double lanes_end(MainWindow& w) { return w.host()->lanes() ? w.host()->lanes()->end_s : 0; }

TEST(LiveWindow, FollowsTheFeedPausesScrubsBackAndReturnsToLiveWhileRecordingGoesOn) {
  testing::TempDir dir;
  const std::string record = dir.file("live.log.gz");
  MainWindow w(options());
  w.resize(1600, 1000);
  w.show();
  ASSERT_TRUE(w.open_live(loopback(record))) << w.status_text().toStdString();
  ASSERT_TRUE(w.live()->active());
  EXPECT_TRUE(w.live()->following());
  Sender sender(*w.live()->feed(), 4.0);

  // Live: the timeline grows and the field shows the newest frame.
  ASSERT_TRUE(QTest::qWaitFor([&] { return lanes_end(w) > 2.0; }, 20000));
  const double end_before = lanes_end(w);
  ASSERT_TRUE(QTest::qWaitFor([&] { return lanes_end(w) > end_before + 1.0; }, 20000));
  EXPECT_TRUE(w.live()->following());
  ASSERT_TRUE(w.current_index());
  EXPECT_GE(*w.current_index() + 30, frames(w)) << "the view lags the feed";
  EXPECT_TRUE(w.status_text().startsWith("Live: ")) << w.status_text().toStdString();
  EXPECT_TRUE(w.action("live_return")->text().contains("LIVE"));
  // The SDA decides each frame as it arrives, not a chunk of frames later.
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.host()->session()->decision_count() > 0; }, 10000));

  // Pause (Space): the view stays; frames, lanes and the recorded log go on growing.
  w.action("play")->trigger();
  EXPECT_FALSE(w.live()->following());
  const std::size_t paused_at = *w.current_index();
  const std::uint64_t packets_paused = packets(w);
  const std::size_t frames_paused = frames(w);
  ASSERT_TRUE(QTest::qWaitFor([&] { return std::filesystem::exists(record); }, 5000));
  const auto bytes_paused = std::filesystem::file_size(record);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] {
        return packets(w) > packets_paused + 400 && frames(w) > frames_paused + 60 &&
               std::filesystem::file_size(record) > bytes_paused;
      },
      20000));
  EXPECT_EQ(*w.current_index(), paused_at);
  EXPECT_TRUE(w.action("live_return")->text().startsWith("Return to live"))
      << w.action("live_return")->text().toStdString();

  // Scrub back: the frame at that time, still not live.
  w.seek(1.0);
  EXPECT_EQ(*w.current_index(), *w.host()->session()->index_at(1.0));
  EXPECT_FALSE(w.live()->following());

  // Return to live (L): the newest frame, followed again.
  w.action("live_return")->trigger();
  EXPECT_TRUE(w.live()->following());
  EXPECT_EQ(*w.current_index(), frames(w) - 1);
  const std::size_t back_at = *w.current_index();
  ASSERT_TRUE(QTest::qWaitFor([&] { return *w.current_index() > back_at + 20; }, 20000));

  // End the run: everything received is in the window and in the recorded log, frame for
  // frame what a log reader makes of that log.
  const std::uint64_t sent = sender.finish();
  EXPECT_TRUE(sender.ok());
  ASSERT_TRUE(QTest::qWaitFor([&] { return packets(w) == sent; }, 10000))
      << packets(w) << " of " << sent;
  w.action("live_end")->trigger();
  ASSERT_TRUE(testing::wait_until_settled(w));
  EXPECT_TRUE(w.live()->feed()->state().ended);
  auto stream = world::WorldStream::open(record, testing::default_options().world);
  ASSERT_TRUE(stream) << stream.error().to_string();
  std::size_t n = 0;
  world::WorldFrame f, g;
  while (stream->next(f)) {
    ASSERT_TRUE(w.host()->session()->frame(n, g)) << "frame " << n << " missing";
    EXPECT_TRUE(testing::same_frame(f, g)) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, frames(w));
  EXPECT_EQ(stream->stats().records, sent);
  EXPECT_EQ(w.host()->session()->origin(), stream->first_record_time());
}

TEST(LiveWindow, NoPacketsForTwoSecondsIsShownInTheWindow) {
  MainWindow w(options());
  w.show();
  ASSERT_TRUE(w.open_live(loopback()));
  ASSERT_TRUE(QTest::qWaitFor([&] { return w.status_text().contains("no packets for"); }, 10000))
      << w.status_text().toStdString();
  const QString vision = QString("vision 127.0.0.1:%1").arg(w.live()->feed()->local_port(0));
  EXPECT_TRUE(w.status_text().contains(vision)) << w.status_text().toStdString();
  EXPECT_TRUE(w.action("live_return")->text().startsWith("No packets for"));
}

TEST(LiveWindow, AddressInUseIsAClearMessageAndNoLiveRun) {
  auto taken = net::UdpReceiver::open({net::Endpoint{"127.0.0.1", 0}});
  ASSERT_TRUE(taken);
  auto request = loopback();
  request.endpoints[0].port = taken->local_port(0);
  MainWindow w(options());
  EXPECT_FALSE(w.open_live(request));
  EXPECT_TRUE(w.status_text().contains("address in use")) << w.status_text().toStdString();
  EXPECT_FALSE(w.live()->active());
}

TEST(LiveWindow, InterfaceThatDoesNotExistIsAClearMessage) {
  LiveRequest request;
  request.endpoints = {{"224.5.23.2", 0}, {"224.5.23.1", 0}, {"224.5.23.2", 0}};
  request.interface_name = "nosuch9";
  MainWindow w(options());
  EXPECT_FALSE(w.open_live(request));
  EXPECT_TRUE(w.status_text().contains("nosuch9: no such network interface"))
      << w.status_text().toStdString();
}

TEST(LiveWindow, OpeningALogEndsTheLiveRunAndClosesItsRecordedLog) {
  testing::TempDir dir;
  const std::string record = dir.file("live.log");
  MainWindow w(options());
  ASSERT_TRUE(w.open_live(loopback(record)));
  ASSERT_TRUE(w.open_log(QString::fromStdString(testing::sample_log())));
  EXPECT_FALSE(w.live()->active());
  // A log of no records, closed: its header is whole.
  auto reopened = world::WorldStream::open(record, {});
  EXPECT_TRUE(reopened) << reopened.error().to_string();
}

}  // namespace
}  // namespace skillscope::ui
