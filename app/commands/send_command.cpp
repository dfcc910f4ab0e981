// `skillscope send LOG [--speed X] [--from SEC] [--loop]`: plays a log onto the league's
// feeds at its recorded pace, to test `live`, the GUI and other tools without a field.
#include <iostream>

#include "analyzers/live/log_player.h"
#include "app/commands/commands.h"
#include "app/commands/option_checks.h"
#include "core/net/udp_sender.h"

namespace skillscope::app {
namespace {

struct Args {
  std::string log;
  std::string vision = "224.5.23.2:10006", referee = "224.5.23.1:10003",
              tracker = "224.5.23.2:10010";
  std::string interface_name;
  double speed = 1, from_s = 0;
  bool loop = false;
};

int run(const Args& a) {
  auto fail = [](const Error& e) {
    std::cerr << "skillscope send: " << e.to_string() << "\n";
    return exit_code_for(e);
  };
  std::vector<net::Endpoint> targets;
  for (const auto* text : {&a.vision, &a.referee, &a.tracker}) {
    auto e = net::parse_endpoint(*text);
    if (!e) return fail(e.error());
    targets.push_back(*e);
  }
  auto sender = net::UdpSender::open(targets, a.interface_name);
  if (!sender) return fail(sender.error());
  live::PlayOptions options{a.speed, a.from_s, a.loop};
  live::PlayStop stop;  // the player runs on this thread: nothing stops it but its end
  live::PlayStats stats;
  const auto played = live::LogPlayer::play(
      a.log, options,
      [&](live::Stream s, std::span<const std::uint8_t> bytes) {
        return sender->send(static_cast<std::size_t>(s), bytes);
      },
      stop, stats);
  std::cout << "sent " << stats.sent << " packets (" << stats.skipped << " records skipped)\n";
  if (!played) return fail(played.error());
  return kExitOk;
}

}  // namespace

void add_send_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("send", "Play a log onto the league's feeds at its recorded pace");
  auto a = std::make_shared<Args>();
  cmd->add_option("LOG", a->log, "Log file (plain or gzip)")->required();
  cmd->add_option("--vision", a->vision, "Vision feed, ADDRESS:PORT")->capture_default_str();
  cmd->add_option("--referee", a->referee, "Referee feed, ADDRESS:PORT")->capture_default_str();
  cmd->add_option("--tracker", a->tracker, "Tracker feed, ADDRESS:PORT")->capture_default_str();
  cmd->add_option("--interface", a->interface_name,
                  "Network interface multicast leaves by (default: the system's)");
  cmd->add_option("--speed", a->speed, "Pace relative to the recording (2: twice as fast)")
      ->check(finite_range(1e-3, 1e6));
  cmd->add_option("--from", a->from_s, "Start this many seconds after the log's first record")
      ->check(non_negative_finite());
  cmd->add_flag("--loop", a->loop, "Start again after the end, until interrupted");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
