// The GUI on a one-hour synthetic log, offscreen: time to the first frame on screen, the
// longest event-loop stall while the workers index, seek + repaint latency, and drawing
// one frame with every overlay at 1920x1080 (p50 / p99 / max).
#include <CLI/CLI.hpp>
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "analyzers/replay/frame_view.h"
#include "analyzers/replay/replay_options.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/percentile.h"
#include "ui/main_window.h"
#include "ui/screenshot.h"

namespace {

using namespace skillscope;
using bench::percentile;

void print(const char* what, const std::vector<double>& v, const char* goal) {
  std::printf("  %-38s p50 %7.2f ms  p99 %7.2f ms  max %7.2f ms  %s\n", what, percentile(v, 0.5),
              percentile(v, 0.99), v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()), goal);
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  CLI::App cli{"GUI benchmark"};
  double minutes = 60;
  std::string dir = "/tmp/skillscope-bench", log;
  cli.add_option("--minutes", minutes, "Length of the synthetic log");
  cli.add_option("--dir", dir, "Where the generated logs are kept between runs");
  cli.add_option("--log", log, "Benchmark this log instead of the synthetic one");
  CLI11_PARSE(cli, argc, argv);
  if (log.empty()) log = bench::synthetic_log(dir, minutes);
  if (log.empty()) return 1;
  QApplication app(argc, argv);
  ui::GuiOptions options;
  options.replay = replay::options_from_config("").value();
  options.dialogs = false;
  options.replay.worker_nice = 5;  // as skillscope-gui runs them
  ui::MainWindow window(options);
  window.resize(1920, 1080);
  window.show();

  // The event loop's longest gap between 2 ms ticks while indexing: what a user feels.
  QElapsedTimer since_tick;
  double stall_ms = 0;
  QTimer ticker;
  ticker.setInterval(2);
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    if (since_tick.isValid()) stall_ms = std::max(stall_ms, since_tick.nsecsElapsed() / 1e6);
    since_tick.restart();
  });
  QElapsedTimer clock;
  clock.start();
  if (!window.open_log(QString::fromStdString(log))) return 1;
  {
    // open_log returns at once; the window shows frame 0 when the host's poll sees it.
    QEventLoop first;
    QObject::connect(window.host(), &ui::SessionHost::progressed, &first, [&] {
      if (window.current_index()) first.quit();
    });
    if (!window.current_index()) first.exec();
  }
  window.field_view()->repaint();
  const double first_ms = clock.nsecsElapsed() / 1e6;
  ticker.start();
  std::mt19937_64 rng(5);
  std::vector<double> seeks_indexing;
  QTimer scrub;  // a user scrubbing the timeline while it fills
  scrub.setInterval(50);
  QObject::connect(&scrub, &QTimer::timeout, [&] {
    QElapsedTimer t;
    t.start();
    window.seek(static_cast<double>(rng() % 1000) / 1000.0 * window.playback()->end());
    window.field_view()->repaint();
    seeks_indexing.push_back(t.nsecsElapsed() / 1e6);
  });
  scrub.start();
  QEventLoop loop;
  QObject::connect(window.host(), &ui::SessionHost::finished, &loop, &QEventLoop::quit);
  loop.exec();
  const double done_s = clock.nsecsElapsed() / 1e9;
  ticker.stop();
  scrub.stop();

  std::vector<double> seeks, draws;
  auto& s = *window.host()->session();
  for (int k = 0; k < 400; ++k) {
    QElapsedTimer t;
    t.start();
    window.seek(static_cast<double>(rng() % 100000) / 100000.0 * window.playback()->end());
    window.field_view()->repaint();
    seeks.push_back(t.nsecsElapsed() / 1e6);
  }
  std::vector<double> timeline;
  for (int k = 0; k < 100; ++k) {
    QElapsedTimer t;
    t.start();
    window.timeline()->repaint();
    timeline.push_back(t.nsecsElapsed() / 1e6);
  }
  // Drawing alone, on frames with a decision so that every overlay has something to draw.
  replay::FrameView view;
  int drawn = 0;
  for (int k = 0; k < 20000 && drawn < 400; ++k) {
    const std::size_t i = rng() % s.frame_count();
    if (!replay::frame_view(s, i, view) || !view.decision) continue;
    QElapsedTimer t;
    t.start();
    const QImage img =
        ui::render_frame(view, options.replay.skills, ui::OverlaySet::all(), QSize(1920, 1080));
    draws.push_back(t.nsecsElapsed() / 1e6);
    ++drawn;
  }
  // The same in the window's field view, as a user's repaint draws it (the field's lines
  // come from the view's cached layer).
  std::vector<double> widget_draws;
  window.field_view()->resize(1920, 1080);
  for (int k = 0; k < 20000 && widget_draws.size() < 400; ++k) {
    const std::size_t i = rng() % s.frame_count();
    if (!replay::frame_view(s, i, view) || !view.decision) continue;
    window.field_view()->set_view(view);
    QElapsedTimer t;
    t.start();
    window.field_view()->repaint();
    widget_draws.push_back(t.nsecsElapsed() / 1e6);
  }
  std::printf("[gui] %s (%zu frames, %zu decisions)\n", log.c_str(), s.frame_count(),
              s.decision_count());
  std::printf("  first frame on screen %8.1f ms (goal < 500)\n", first_ms);
  std::printf("  every lane complete   %8.2f s\n", done_s);
  std::printf("  longest event-loop stall while indexing %6.2f ms (goal < 20)\n", stall_ms);
  print("seek + repaint while indexing", seeks_indexing, "");
  print("seek + repaint after", seeks, "(goal p99 < 50)");
  print("draw 1920x1080, every overlay (image)", draws, "");
  print("field view repaint 1920x1080, every overlay", widget_draws, "(goal p99 < 8)");
  print("timeline repaint, whole hour in view", timeline, "");
  return 0;
}
