// Latency of `live` from packet to decision: synthetic camera packets of 22 robots (11 a
// side, one of them carrying the ball so that the SDA runs on every frame) sent over
// loopback UDP at their capture pace, received by the live loop's receiver and fed to a
// live session; for each packet that completes a frame (fused, analysed, the SDA decided for
// each carrier) the time from just before its send to the end of the session's add().
// Not run by ctest.
//   live_bench [--seconds S=20] [--speed X=2] [--record]
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "analyzers/live/live_session.h"
#include "core/config/project_config.h"
#include "core/net/udp_receiver.h"
#include "core/net/udp_sender.h"
#include "tests/bench/percentile.h"
#include "tests/support/synthetic_vision.h"
#include "tests/support/temp_dir.h"

namespace skillscope::bench {
namespace {

using Clock = std::chrono::steady_clock;

testing::SyntheticScene scene_22() {
  auto s = testing::match_like_scene();  // 6 + 6 robots and a ball kicked every 4 s
  for (std::uint32_t id = 6; id < 11; ++id) {
    for (auto team : {world::TeamColor::kYellow, world::TeamColor::kBlue}) {
      const double side = team == world::TeamColor::kYellow ? -1.0 : 1.0;
      const Eigen::Vector2d c(side * (1.0 + 0.5 * (id - 6)), 2.2 - 0.9 * (id - 6));
      s.robots.push_back(
          [=](double t) { return testing::circle_robot(team, id, c, 0.4, 0.5, id, 0.0, t); });
    }
  }
  auto ball = s.ball;
  // Yellow 11 (the 22nd robot) sits behind the ball, facing it: the SDA has a carrier.
  s.robots.push_back([ball](double t) {
    testing::RobotTruth r;
    r.team = world::TeamColor::kYellow;
    r.id = 11;
    const auto b = ball(t);
    r.pos = (b ? b->pos : Eigen::Vector2d::Zero()) - Eigen::Vector2d(0.085, 0);
    r.vel = b ? b->vel : Eigen::Vector2d::Zero();
    return r;
  });
  return s;
}

int run(double seconds, double speed, bool record) {
  struct Packet {
    std::int64_t ns;
    std::string bytes;
  };
  std::vector<Packet> packets;
  testing::VisionSimOptions vo;
  vo.duration = seconds;
  vo.rate_hz = 75;
  testing::generate_vision(scene_22(), vo, [&](std::int64_t ns, const SSL_WrapperPacket& p) {
    packets.push_back({ns, p.SerializeAsString()});
  });

  auto rx = net::UdpReceiver::open({{"127.0.0.1", 0}});
  if (!rx) return std::fprintf(stderr, "%s\n", rx.error().to_string().c_str()), 1;
  auto tx = net::UdpSender::open({{"127.0.0.1", rx->local_port(0)}});
  if (!tx) return std::fprintf(stderr, "%s\n", tx.error().to_string().c_str()), 1;
  auto cfg = project::load_project_config("");
  testing::TempDir dir;
  live::LiveOptions lo;
  lo.analysis.config = cfg->analyzers;
  lo.analysis.skills = cfg->skills;
  lo.analysis.world.fusion = cfg->fusion;
  if (record) lo.record_path = dir.file("bench.log.gz");
  auto session = live::LiveSession::start(lo);
  if (!session) return 1;

  // Send times by packet index; the vision feed is one socket, so packets arrive in order.
  std::vector<Clock::time_point> sent(packets.size());
  std::atomic<std::size_t> sent_count{0};
  std::thread sender([&] {
    const auto start = Clock::now();
    for (std::size_t i = 0; i < packets.size(); ++i) {
      const auto due =
          start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                      (packets[i].ns - packets.front().ns) * 1e-9 / speed));
      std::this_thread::sleep_until(due);  // the sender's pace, not the code measured
      sent[i] = Clock::now();
      sent_count.store(i + 1, std::memory_order_release);
      (void)tx->send(0, {reinterpret_cast<const std::uint8_t*>(packets[i].bytes.data()),
                         packets[i].bytes.size()});
    }
  });
  std::vector<double> latency_ms, add_ms;
  std::size_t received = 0, decided = 0;
  std::uint64_t frames = 0;
  while (received < packets.size()) {
    auto d = rx->receive(Duration::seconds(2));
    if (!d) break;
    const auto t0 = Clock::now();
    if (!session->add(live::Stream::kVision, d->received, d->bytes)) return 1;
    const auto t1 = Clock::now();
    const auto now_frames = session->status().frames;
    const std::size_t i = received++;
    if (now_frames > frames && i < sent_count.load(std::memory_order_acquire)) {
      const auto status = session->status();
      if (status.teams[0].choice || status.teams[1].choice) ++decided;
      latency_ms.push_back(std::chrono::duration<double, std::milli>(t1 - sent[i]).count());
      add_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    frames = now_frames;
  }
  sender.join();
  auto result = session->finish();
  std::printf(
      "live_bench: 22 robots (11 a side, one carrying the ball), 4 cameras at 75 Hz, "
      "%.0f s of play sent at %.1fx over loopback UDP%s\n",
      seconds, speed, record ? ", recorded (gzip)" : "");
  std::printf("  packets sent %zu, received %zu, frames %llu (%zu with an SDA decision)\n",
              packets.size(), received, static_cast<unsigned long long>(frames), decided);
  std::printf("  packet to decision: p50 %.3f ms, p99 %.3f ms, max %.3f ms (%zu frames)\n",
              percentile(latency_ms, 0.5), percentile(latency_ms, 0.99),
              percentile(latency_ms, 1.0), latency_ms.size());
  std::printf("  of which the session (fusion, analyzers, SDA): p50 %.3f ms, p99 %.3f ms\n",
              percentile(add_ms, 0.5), percentile(add_ms, 0.99));
  return result && received == packets.size() ? 0 : 1;
}

}  // namespace
}  // namespace skillscope::bench

int main(int argc, char** argv) {
  CLI::App app{"live_bench: packet-to-decision latency of skillscope live"};
  double seconds = 20, speed = 2;
  bool record = false;
  app.add_option("--seconds", seconds, "Seconds of synthetic play")->check(CLI::Range(1.0, 3600.0));
  app.add_option("--speed", speed, "Send pace relative to capture")->check(CLI::Range(0.1, 100.0));
  app.add_flag("--record", record, "Also record the feed to a gzip log as live --record does");
  CLI11_PARSE(app, argc, argv);
  return skillscope::bench::run(seconds, speed, record);
}
