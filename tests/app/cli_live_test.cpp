// `skillscope live` and `skillscope send` run as a user runs them, over loopback only
// (unicast to 127.0.0.1 on ports the system picked).
#include <gtest/gtest.h>

#include "core/net/udp_receiver.h"
#include "tests/support/log_builder.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace skillscope {
namespace {

using testing::run_command;
using testing::shell_quote;
using testing::TempDir;

std::string bin() { return shell_quote(SKILLSCOPE_BIN); }
const std::string kSample = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";

// Three free loopback ports as --vision/--referee/--tracker options.
std::string free_feeds() {
  auto probe = net::UdpReceiver::open(std::vector<net::Endpoint>(3, {"127.0.0.1", 0}));
  EXPECT_TRUE(probe);
  std::string out;
  const char* names[] = {"--vision", "--referee", "--tracker"};
  for (std::size_t i = 0; i < 3; ++i)
    out += std::string(" ") + names[i] + " 127.0.0.1:" + std::to_string(probe->local_port(i));
  return out;
}

// Starts live in the background, waits (bounded) until it listens, then runs `then`.
std::string live_then(const std::string& live_args, const TempDir& dir, const std::string& then) {
  const auto err = shell_quote(dir.file("live.err"));
  return "{ cd " + shell_quote(dir.path()) + " || exit 8; " + bin() + " live" + live_args +
         " > live.out 2> " + err + " & pid=$!; i=0; until grep -q listening " + err +
         " 2>/dev/null; do i=$((i+1)); [ $i -gt 400 ] && exit 9; sleep 0.025; done; " + then +
         "; wait $pid; rc=$?; cat live.out; cat " + err + " >&2; exit $rc; }";
}

TEST(CliLive, SendPlaysASampleLogThatLiveRecordsAndStoresAsAnalyzeOfTheRecordWould) {
  TempDir dir;
  const auto feeds = free_feeds();
  // Live fuses with the causal ball filter; analyze smooths the ball unless told not to:
  // both read the same config, which asks for the causal filter (docs/cli.md, live).
  const std::string causal = dir.file("causal.pbtxt");
  testing::write_file(causal, "fusion { ball_smoothing_lag_s: 0 }\n");
  const std::string config = " --config " + shell_quote(causal);
  auto r = run_command(
      live_then(feeds + " --record rec.log.gz --db live.db --stop-after-silence 1 -q" + config, dir,
                bin() + " send " + shell_quote(kSample) + feeds + " --speed 40 > send.out"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("received 16830 packets"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rec.log.gz: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("yellow Sim Yellow: "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("no packets for 1 s"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_file(dir.file("send.out")), "sent 16830 packets (0 records skipped)\n");
  const auto d = shell_quote(dir.path());
  auto a = run_command("cd " + d + " && " + bin() + " analyze rec.log.gz --db an.db -q" + config);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // What live stored is what analyze stores for the recorded log.
  EXPECT_NE(r.out.find(a.out), std::string::npos) << r.out << "\n" << a.out;
  for (const std::string what : {"stats --db %", "events --db % --type passes",
                                 "events --db % --type episodes", "events --db % --type threats",
                                 "events --db % --type kicks", "events --db % --type steals"}) {
    auto cmd = [&](const std::string& db) {
      std::string c = what;
      c.replace(c.find('%'), 1, db);
      return run_command("cd " + d + " && " + bin() + " " + c);
    };
    auto l = cmd("live.db"), o = cmd("an.db");
    EXPECT_EQ(l.exit_code, 0) << what;
    EXPECT_EQ(l.out, o.out) << what;
  }
}

TEST(CliLive, CtrlCEndsTheRunCleanlyWithTheLogClosedAndTheRunStored) {
  TempDir dir;
  const auto feeds = free_feeds();
  auto r = run_command(live_then(
      feeds + " --record rec.log.gz --db live.db -q", dir,
      bin() + " send " + shell_quote(kSample) + feeds +
          " --speed 4 > /dev/null & sender=$!; sleep 1.5; kill -INT $pid; wait $pid; live_rc=$?; "
          "kill $sender; wait $sender; exit $live_rc"));
  // The script exits with live's code before printing; read its files instead.
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto err = testing::read_file(dir.file("live.err"));
  EXPECT_NE(err.find("skillscope live: interrupted"), std::string::npos) << err;
  EXPECT_NE(testing::read_file(dir.file("live.out")).find("rec.log.gz: "), std::string::npos);
  auto info = run_command(bin() + " info " + shell_quote(dir.file("rec.log.gz")));
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(info.err, "");  // closed: no cut gzip stream, no truncated record
  auto stats = run_command(bin() + " stats --db " + shell_quote(dir.file("live.db")));
  EXPECT_EQ(stats.exit_code, 0) << stats.err;
  EXPECT_NE(stats.out.find("rec.log.gz"), std::string::npos) << stats.out;
}

TEST(CliLive, NoPacketsForTheGivenTimeEndsTheRunWithAMessageNamingTheFeeds) {
  TempDir dir;
  auto r = run_command(bin() +
                       " live --vision 127.0.0.1:0 --referee 127.0.0.1:0 --tracker "
                       "127.0.0.1:0 --stop-after-silence 0.5 -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no packets for 0.5 s on vision 127.0.0.1:0, referee 127.0.0.1:0, "
                       "tracker 127.0.0.1:0: the run ends"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("received 0 packets"), std::string::npos) << r.out;
}

TEST(CliLive, AddressInUseIsAClearMessage) {
  auto taken = net::UdpReceiver::open({{"127.0.0.1", 0}});
  ASSERT_TRUE(taken);
  const auto at = "127.0.0.1:" + std::to_string(taken->local_port(0));
  auto r = run_command(bin() + " live --vision " + at + " --stop-after-silence 0.1 -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(at + ": cannot bind: address in use"), std::string::npos) << r.err;
}

TEST(CliLive, InterfaceThatDoesNotExistIsAClearMessage) {
  auto r = run_command(bin() + " live --interface no-such-if0 --stop-after-silence 0.1 -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("interface no-such-if0: no such network interface (there are: "),
            std::string::npos)
      << r.err;
}

TEST(CliLive, DbWithoutRecordIsAUsageError) {
  auto r = run_command(bin() + " live --db x.db");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--db needs --record"), std::string::npos) << r.err;
}

TEST(CliLive, MalformedFeedIsAUsageError) {
  auto r = run_command(bin() + " live --vision 224.5.23.2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected IPv4ADDRESS:PORT"), std::string::npos) << r.err;
}

TEST(CliSend, MissingLogIsAnErrorNamingIt) {
  auto r = run_command(bin() + " send /nonexistent/x.log.gz --vision 127.0.0.1:9");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/x.log.gz"), std::string::npos) << r.err;
}

TEST(CliSend, SpeedOutOfRangeIsAUsageError) {
  auto r = run_command(bin() + " send " + shell_quote(kSample) + " --speed 0");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace skillscope
