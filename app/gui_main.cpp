// skillscope-gui: replay an SSL log with skill overlays (docs/gui.md), or render one frame
// to an image with --screenshot and exit.
#include <CLI/CLI.hpp>
#include <QApplication>
#include <QTimer>
#include <cstdio>
#include <iostream>

#include "analyzers/replay/frame_view.h"
#include "app/commands/commands.h"
#include "app/commands/option_checks.h"
#include "analyzers/replay/replay_options.h"
#include "analyzers/store/database.h"
#include "analyzers/store/run_writer.h"
#include "core/config/project_config.h"
#include "core/net/endpoint.h"
#include "ui/main_window.h"
#include "ui/screenshot.h"
#include "ui/window_shot.h"

namespace {

using namespace skillscope;

struct Args {
  std::string log, config, db, world = "fused", screenshot, size = "1920x1080", overlays = "all",
                               panel, query, variant;
  std::optional<double> at;
  bool live = false;
  std::string vision = "224.5.23.2:10006", referee = "224.5.23.1:10003",
              tracker = "224.5.23.2:10010", interface_name, record;
};

// The feeds --live listens to, as `skillscope live` takes them; a malformed ADDRESS:PORT is
// named on standard error.
std::optional<ui::LiveRequest> live_request(const Args& a) {
  ui::LiveRequest r;
  for (const auto& [name, text] :
       {std::pair{"--vision", &a.vision}, std::pair{"--referee", &a.referee},
        std::pair{"--tracker", &a.tracker}}) {
    auto e = net::parse_endpoint(*text);
    if (!e) {
      std::cerr << "skillscope-gui: " << name << ": " << e.error().message << "\n";
      return std::nullopt;
    }
    r.endpoints.push_back(*e);
  }
  r.interface_name = QString::fromStdString(a.interface_name);
  r.record = QString::fromStdString(a.record);
  return r;
}

int screenshot(const Args& a, const ui::GuiOptions& options, QSize size) {
  auto session = replay::ReplaySession::open(a.log, options.replay);
  if (!session) {
    std::cerr << "skillscope-gui: " << session.error().to_string() << "\n";
    return app::kExitFailed;
  }
  auto& s = **session;
  s.start();
  s.wait();
  for (const auto& e : s.problems()) std::cerr << "skillscope-gui: " << e.to_string() << "\n";
  const auto i = s.index_at(a.at.value_or(0));
  replay::FrameView view;
  if (!i || !replay::frame_view(s, *i, view)) {
    std::cerr << "skillscope-gui: " << a.log << ": no frame to draw\n";
    return app::kExitFailed;
  }
  QString error;
  if (!ui::save_frame(QString::fromStdString(a.screenshot), view, options.replay.skills,
                      options.overlays, size, &error)) {
    std::cerr << "skillscope-gui: " << error.toStdString() << "\n";
    return app::kExitFailed;
  }
  std::cerr << "skillscope-gui: wrote " << a.screenshot << " (frame " << view.frame.index << " at "
            << view.t << " s)\n";
  return s.complete() ? app::kExitOk : app::kExitFailed;
}

int window_screenshot(const Args& a, ui::GuiOptions options, QSize size) {
  options.dialogs = false;
  ui::MainWindow window(options);
  ui::WindowShot shot{QString::fromStdString(a.log),
                      QString::fromStdString(a.panel),
                      QString::fromStdString(a.query),
                      QString::fromStdString(a.variant),
                      a.at.value_or(0),
                      size};
  QString error;
  if (!ui::save_window_shot(window, shot, QString::fromStdString(a.screenshot), &error)) {
    std::cerr << "skillscope-gui: " << error.toStdString() << "\n";
    return app::kExitFailed;
  }
  std::cerr << "skillscope-gui: wrote " << a.screenshot << " (the window, " << a.panel
            << " in front)\n";
  return app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"skillscope-gui: replay an SSL log with skill overlays"};
  Args a;
  cli.add_option("LOG", a.log, "Log file (plain or gzip)");
  cli.add_option("--config", a.config, "Config file (.pbtxt) for the SDA, skills and analyzers");
  cli.add_option("--variant", a.variant,
                 "A second config (.pbtxt), B, for the variant view: lanes, ghost, divergences");
  cli.add_option("--db", a.db,
                 "Analysis database (skillscope analyze --db): read this log's events from it; "
                 "with --live, store the run in it (with --record) at half-time and at the end");
  cli.add_option("--world", a.world, "Frame source: fused, tracked or tracked:SOURCE");
  cli.add_option("--at", a.at, "Start at this time, s after the log's first record")
      ->check(app::non_negative_finite());
  auto* shot = cli.add_option("--screenshot", a.screenshot,
                              "Render the frame at --at to this PNG or SVG and exit");
  cli.add_option("--size", a.size, "Screenshot size, WxH")->needs(shot);
  cli.add_option("--overlays", a.overlays,
                 "Overlays to draw: all, none or a list such as skill,threat,path");
  auto* panel =
      cli.add_option("--panel", a.panel,
                     "With --screenshot: the whole window with this panel in front")
          ->check(CLI::IsMember({"window", "events", "table1", "plots", "bookmarks", "variant"}))
          ->needs(shot);
  cli.add_option("--query", a.query, "With --panel: the events panel's query")->needs(panel);
  auto* live = cli.add_flag("--live", a.live,
                            "Show the league's feeds as they arrive (no LOG): pause, scrub back, "
                            "return to live; recorded with --record");
  live->excludes(shot);
  cli.add_option("--vision", a.vision, "With --live: vision feed, ADDRESS:PORT")
      ->capture_default_str()
      ->needs(live);
  cli.add_option("--referee", a.referee, "With --live: referee feed, ADDRESS:PORT")
      ->capture_default_str()
      ->needs(live);
  cli.add_option("--tracker", a.tracker, "With --live: tracker feed, ADDRESS:PORT")
      ->capture_default_str()
      ->needs(live);
  cli.add_option("--interface", a.interface_name,
                 "With --live: the network interface the multicast groups are joined on")
      ->needs(live);
  cli.add_option("--record", a.record,
                 "With --live: write the feeds to this log as they arrive (gzip when .gz)")
      ->needs(live);
  cli.set_version_flag("--version", std::string(SKILLSCOPE_VERSION));
  app::reject_non_finite_numbers(cli);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? app::kExitOk : app::kExitUsage;
  }
  ui::GuiOptions options;
  std::string bad;
  auto overlays = ui::OverlaySet::parse(a.overlays, &bad);
  if (!overlays) {
    std::cerr << "skillscope-gui: unknown overlay '" << bad << "' (known:";
    for (const auto& i : ui::overlay_infos()) std::cerr << " " << i.key;
    std::cerr << ")\n";
    return app::kExitUsage;
  }
  options.overlays = *overlays;
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 16384 ||
      h > 16384) {
    std::cerr << "skillscope-gui: --size wants WxH between 64 and 16384, got '" << a.size << "'\n";
    return app::kExitUsage;
  }
  auto replay_options = replay::options_from_config(a.config, a.world);
  if (!replay_options) {
    std::cerr << "skillscope-gui: " << replay_options.error().to_string() << "\n";
    return app::exit_code_for(replay_options.error());
  }
  options.replay = std::move(*replay_options);
  options.replay.database = a.db;
  options.replay.worker_nice = 5;  // the window stays responsive while the workers run
  if (!a.variant.empty()) {
    // A bad file is a usage error before any window opens, named as every command names it.
    if (auto v = replay::variant_options_from_config(a.variant); !v) {
      std::cerr << "skillscope-gui: --variant " << a.variant << ": " << v.error().to_string()
                << "\n";
      return app::exit_code_for(v.error());
    }
  }
  if (!a.screenshot.empty()) {
    if (!a.variant.empty() && a.panel.empty()) {
      std::cerr << "skillscope-gui: --variant with --screenshot needs --panel (the window)\n";
      return app::kExitUsage;
    }
    if (a.log.empty()) {
      std::cerr << "skillscope-gui: --screenshot needs a LOG\n";
      return app::kExitUsage;
    }
    // No display is needed to render an image.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication qapp(argc, argv);
    if (!a.panel.empty()) return window_screenshot(a, options, QSize(w, h));
    return screenshot(a, options, QSize(w, h));
  }
  std::optional<ui::LiveRequest> live_feeds;
  if (a.live) {
    if (!a.log.empty() || a.at) {
      std::cerr << "skillscope-gui: --live shows the feeds, not a LOG (no LOG or --at)\n";
      return app::kExitUsage;
    }
    if (!a.db.empty() && a.record.empty()) {
      std::cerr << "skillscope-gui: --live --db needs --record (a stored run names its log by "
                   "the recorded file)\n";
      return app::kExitUsage;
    }
    live_feeds = live_request(a);
    if (!live_feeds) return app::kExitUsage;
    options.replay.database.clear();  // --db stores the live run; it is not looked up
    if (!a.db.empty()) {
      // As `skillscope live --db`: the run stored at every half-time and at the end.
      auto db = analyzers::store::Database::open(a.db);
      if (!db) {
        std::cerr << "skillscope-gui: " << db.error().to_string() << "\n";
        return app::exit_code_for(db.error());
      }
      auto shared = std::make_shared<analyzers::store::Database>(std::move(db).value());
      const analyzers::store::RunRecord run{options.replay.config_hash, SKILLSCOPE_VERSION};
      live_feeds->store = [shared, run](const analyzers::LogAnalysis& la) -> Status {
        auto id =
            analyzers::store::write_run(*shared, la.log, run, la.result, la.threats, la.decisions);
        if (!id) return id.error();
        return Status::Ok();
      };
    }
    // Live cannot wait for the future: the causal ball filter unless the config asks for a
    // smoothing lag itself, as `skillscope live` (docs/world.md, "Fixed-lag smoothing").
    if (auto cfg = project::load_project_config(a.config);
        cfg && !cfg->proto.fusion().has_ball_smoothing_lag_s())
      options.replay.world.fusion.ball_smoothing_lag_s = 0;
  }
  QApplication qapp(argc, argv);
  QApplication::setOrganizationName("skillscope");
  QApplication::setApplicationName("skillscope-gui");
  ui::MainWindow window(options);
  window.show();
  if (live_feeds) {
    // An address in use, an interface that does not exist: named here and in the window.
    if (!window.open_live(*live_feeds)) {
      std::cerr << "skillscope-gui: " << window.status_text().toStdString() << "\n";
      return app::kExitFailed;
    }
    if (!a.variant.empty()) window.open_variant(QString::fromStdString(a.variant));
  }
  if (!a.log.empty()) {
    if (!window.open_log(QString::fromStdString(a.log))) return app::kExitFailed;
    if (!a.variant.empty()) window.open_variant(QString::fromStdString(a.variant));
    if (a.at) window.seek(*a.at);
  }
  return qapp.exec();
}
