// `skillscope live [--vision A:P] [--referee A:P] [--tracker A:P] [--interface IF]
// [--record OUT] [--db DB] [--config F]`: the league's feeds through the same analysis as
// `analyze`, a status line per team, the log recorded as it arrives, the run stored.
#include <unistd.h>

#include <iostream>
#include <optional>

#include "analyzers/live/live_loop.h"
#include "analyzers/live/live_session.h"
#include "analyzers/store/database.h"
#include "analyzers/store/run_writer.h"
#include "app/commands/commands.h"
#include "app/commands/option_checks.h"
#include "core/config/project_config.h"
#include "core/net/udp_receiver.h"

namespace skillscope::app {
namespace {

struct Args {
  std::string vision = "224.5.23.2:10006", referee = "224.5.23.1:10003",
              tracker = "224.5.23.2:10010";
  std::string interface_name, record, db, config, world = "fused";
  double silence_end_s = 0;
  bool quiet = false;
};

void print_status(std::ostream& os, const live::LiveStatus& s) {
  os << live::format_run_line(s) << "\n";
  for (const auto& t : s.teams) os << live::format_team_line(t) << "\n";
}

// Stores a live run as `analyze` stores a log's; prints the summary line.
Status store(analyzers::store::Database& db, const analyzers::LogAnalysis& la,
             const analyzers::store::RunRecord& run) {
  auto id = analyzers::store::write_run(db, la.log, run, la.result, la.threats, la.decisions);
  if (!id) return id.error();
  std::cout << la.log.path << ": " << la.result.kicks.size() << " kicks, "
            << la.result.passes.size() << " passes, " << la.result.episodes.size() << " episodes, "
            << la.threats.size() << " threats (run " << id.value() << ", config " << run.config_hash
            << ")\n";
  return Status::Ok();
}

int run(const Args& a) {
  auto fail = [](const Error& e) {
    std::cerr << "skillscope live: " << e.to_string() << "\n";
    return exit_code_for(e);
  };
  if (!a.db.empty() && a.record.empty()) {
    std::cerr << "skillscope live: --db needs --record (a stored run names its log by the "
                 "recorded file)\n";
    return kExitUsage;
  }
  std::vector<net::Endpoint> endpoints;
  std::string listening;
  for (const auto& [name, text] : {std::pair{"vision", &a.vision}, std::pair{"referee", &a.referee},
                                   std::pair{"tracker", &a.tracker}}) {
    auto e = net::parse_endpoint(*text);
    if (!e) return fail(e.error());
    listening += (listening.empty() ? "" : ", ") + std::string(name) + " " + e->to_string();
    endpoints.push_back(*e);
  }
  auto cfg = project::load_project_config(a.config);
  if (!cfg) return fail(cfg.error());
  live::LiveOptions options;
  options.analysis.config = cfg->analyzers;
  options.analysis.skills = cfg->skills;
  options.analysis.world.fusion = cfg->fusion;
  // Live cannot wait for the future: the ball is the causal filter's unless the
  // configuration asks for a smoothing lag itself (docs/world.md, "Fixed-lag smoothing").
  if (!cfg->proto.fusion().has_ball_smoothing_lag_s())
    options.analysis.world.fusion.ball_smoothing_lag_s = 0;
  if (auto s = world::parse_world_source(a.world, options.analysis.world); !s) {
    std::cerr << "skillscope live: --world: " << s.error().message << "\n";
    return exit_code_for(s.error());
  }
  options.analysis.world.on_problem = [](const Error& e) {
    std::cerr << "skillscope live: " << e.to_string() << "\n";
  };
  options.record_path = a.record;
  const analyzers::store::RunRecord run_record{cfg->hash, SKILLSCOPE_VERSION};
  std::optional<analyzers::store::Database> db;
  if (!a.db.empty()) {
    auto d = analyzers::store::Database::open(a.db);
    if (!d) return fail(d.error());
    db.emplace(std::move(d).value());
  }
  auto receiver = net::UdpReceiver::open(endpoints, a.interface_name);
  if (!receiver) return fail(receiver.error());
  receiver->stop_on_interrupt();
  auto session = live::LiveSession::start(std::move(options));
  if (!session) return fail(session.error());
  std::cerr << "skillscope live: listening on " << listening
            << (a.interface_name.empty() ? "" : " (interface " + a.interface_name + ")")
            << (a.record.empty() ? "" : ", recording to " + a.record) << "\n";

  const bool tty = !a.quiet && ::isatty(STDERR_FILENO);
  live::LiveLoopOptions loop;
  loop.streams = {live::Stream::kVision, live::Stream::kReferee, live::Stream::kTracker};
  loop.listening = listening;
  if (a.silence_end_s > 0) loop.silence_end = Duration::seconds(a.silence_end_s);
  loop.on_notice = [](const std::string& text) {
    std::cerr << "skillscope live: " << text << "\n";
  };
  if (!a.quiet) {
    // A terminal gets the block redrawn in place; a file gets it every few seconds.
    loop.status_every = tty ? Duration::milliseconds(500) : Duration::seconds(5);
    bool drawn = false;
    loop.on_status = [tty, drawn](const live::LiveStatus& s) mutable {
      if (tty && drawn) std::cerr << "\33[3F\33[J";
      print_status(std::cerr, s);
      drawn = true;
    };
  }
  if (db) {
    loop.on_half_time = [&](live::LiveSession& s) -> Status {
      auto la = s.snapshot();
      if (!la) return la.error();
      std::cerr << "skillscope live: half-time: storing the run so far\n";
      return store(*db, *la, run_record);
    };
  }
  const auto ended = live::run_live(*receiver, *session, loop);
  int rc = kExitOk;
  if (ended.end == live::LiveEnd::kInterrupted) std::cerr << "skillscope live: interrupted\n";
  if (ended.error) rc = fail(*ended.error);
  const auto status = session->status();
  auto la = session->finish();
  if (!la) return fail(la.error());
  std::cout << "received " << status.packets << " packets";
  if (receiver->truncated() > 0) std::cout << ", " << receiver->truncated() << " cut";
  if (receiver->overflowed() > 0)
    std::cout << ", " << receiver->overflowed() << " dropped (the analysis fell behind)";
  std::cout << "\n";
  print_status(std::cout, session->status());
  if (db) {
    if (auto s = store(*db, *la, run_record); !s) {
      std::cerr << "skillscope live: " << la->log.path << ": not stored: " << s.error().to_string()
                << "\n";
      rc = kExitFailed;
    }
  }
  return rc;
}

}  // namespace

void add_live_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "live", "Analyse the league's vision, referee and tracker feeds as they arrive");
  auto a = std::make_shared<Args>();
  cmd->add_option("--vision", a->vision, "Vision feed, ADDRESS:PORT (multicast or unicast)")
      ->capture_default_str();
  cmd->add_option("--referee", a->referee, "Referee feed, ADDRESS:PORT")->capture_default_str();
  cmd->add_option("--tracker", a->tracker, "Tracker feed, ADDRESS:PORT")->capture_default_str();
  cmd->add_option("--interface", a->interface_name,
                  "Network interface the multicast groups are joined on (default: the system's)");
  cmd->add_option("--record", a->record,
                  "Write the feeds to this log as they arrive (gzip when it ends in .gz)");
  cmd->add_option("--db", a->db,
                  "Store the run in this SQLite database at the end and at half-time "
                  "(needs --record)");
  cmd->add_option("--config", a->config,
                  "Configuration in protobuf text format (default: built-in defaults)");
  cmd->add_option("--world", a->world, "fused (our fusion of raw vision) or tracked[:SOURCE]");
  cmd->add_option("--stop-after-silence", a->silence_end_s,
                  "End the run after this many seconds without a packet (default: never)")
      ->check(finite_range(0, 86400));
  cmd->add_flag("--quiet,-q", a->quiet, "No status lines while the run goes on");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
