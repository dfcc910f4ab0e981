// The analysis panels on a one-hour synthetic log, offscreen: filtering 10,000 events and
// redrawing the events table (goal < 50 ms), and Table 1 over a time range, a half and
// running play (goal < 200 ms), against the whole-log table computed in the same run.
#include <CLI/CLI.hpp>
#include <QApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "analyzers/replay/event_rows.h"
#include "analyzers/replay/range_stats.h"
#include "analyzers/replay/replay_session.h"
#include "analyzers/replay/replay_options.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/percentile.h"
#include "ui/events_panel.h"

namespace {

using namespace skillscope;
using bench::percentile;

void print(const char* what, const std::vector<double>& v, const char* goal) {
  std::printf("  %-44s p50 %7.2f ms  p99 %7.2f ms  max %7.2f ms  %s\n", what, percentile(v, 0.5),
              percentile(v, 0.99), v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()), goal);
}

template <typename Fn>
std::vector<double> timed(int n, Fn&& fn) {
  std::vector<double> out;
  for (int k = 0; k < n; ++k) {
    QElapsedTimer t;
    t.start();
    fn(k);
    out.push_back(t.nsecsElapsed() / 1e6);
  }
  return out;
}

// At least `n` rows: the log's own, repeated with shifted times when it has fewer.
std::vector<replay::EventRow> at_least(std::vector<replay::EventRow> rows, std::size_t n,
                                       double span) {
  const std::size_t base = rows.size();
  for (std::size_t k = 1; base > 0 && rows.size() < n; ++k) {
    for (std::size_t i = 0; i < base && rows.size() < n; ++i) {
      replay::EventRow r = rows[i];
      r.t += span * static_cast<double>(k);
      r.t_end += span * static_cast<double>(k);
      rows.push_back(std::move(r));
    }
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  CLI::App cli{"Analysis panels benchmark"};
  double minutes = 60;
  std::size_t events = 10000;
  std::string dir = "/tmp/skillscope-bench", log;
  cli.add_option("--minutes", minutes, "Length of the synthetic log");
  cli.add_option("--events", events,
                 "Rows the events table filters (the log's, repeated when it has fewer)");
  cli.add_option("--dir", dir, "Where the generated logs are kept between runs");
  cli.add_option("--log", log, "Benchmark this log instead of the synthetic one");
  CLI11_PARSE(cli, argc, argv);
  if (log.empty()) log = bench::synthetic_log(dir, minutes);
  if (log.empty()) return 1;
  QApplication app(argc, argv);

  auto options = replay::options_from_config("").value();
  options.decisions = false;  // the panels read the analyzers' events only
  auto session = replay::ReplaySession::open(log, options);
  if (!session) {
    std::fprintf(stderr, "%s\n", session.error().to_string().c_str());
    return 1;
  }
  (*session)->start();
  (*session)->wait();
  const auto analysis = (*session)->analysis();
  const auto lanes = (*session)->lanes();
  const Timestamp origin = *(*session)->origin();

  QElapsedTimer build;
  build.start();
  auto own = replay::build_event_rows(analysis->result, analysis->threats, *lanes, origin);
  const double build_ms = build.nsecsElapsed() / 1e6;
  const std::size_t own_rows = own.size();
  auto rows = at_least(std::move(own), events, lanes->end_s);

  const char* queries[] = {"kind = pass and outcome = intercepted and threat_at_start",
                           "team = blue and robot < 3", "kind = episode and not agrees",
                           "t > 600 and t < 1800 or kind = steal", ""};
  const auto engine = timed(200, [&](int k) {
    replay::EventFilter f;
    f.query = replay::EventQuery::parse(queries[k % 5]).value();
    volatile std::size_t n = replay::filter_rows(rows, f).size();
    (void)n;
  });
  ui::EventsPanel panel;
  panel.resize(1500, 400);
  panel.show();
  panel.set_rows(rows);
  const auto widget = timed(100, [&](int k) {
    panel.set_query(queries[k % 5]);
    panel.table()->viewport()->repaint();
  });

  const replay::RangeStatsInput in{&analysis->result, lanes.get(), origin, "", ""};
  const auto whole = timed(50, [&](int) { (void)replay::range_stats(in, std::nullopt); });
  std::mt19937_64 rng(13);
  const auto ranged = timed(200, [&](int) {
    const double a = static_cast<double>(rng() % 10000) / 10000.0 * lanes->end_s;
    const double b = a + static_cast<double>(rng() % 10000) / 10000.0 * (lanes->end_s - a);
    (void)replay::range_stats(in, replay::between(a, b));
  });
  const auto halves = timed(50, [&](int k) {
    (void)replay::range_stats(in, k % 2 ? replay::half_range(*lanes, world::Stage::kNormalFirstHalf)
                                        : replay::running_play(*lanes));
  });

  std::printf(
      "[panels] %s (%zu frames, %.0f s; %zu episodes, %zu passes, %zu running-play stretches)\n",
      log.c_str(), (*session)->frame_count(), lanes->end_s, analysis->result.episodes.size(),
      analysis->result.passes.size(), lanes->running.size());
  std::printf("  event rows of the log %zu, built in %.1f ms; filtered: %zu rows%s\n", own_rows,
              build_ms, rows.size(), rows.size() > own_rows ? " (the log's repeated)" : "");
  print("filter rows (engine, 5 queries)", engine, "");
  print("filter + redraw the events table (widget)", widget, "(goal < 50)");
  print("Table 1, whole log (baseline)", whole, "");
  print("Table 1, random time range", ranged, "(goal < 200)");
  print("Table 1, first half / running play", halves, "(goal < 200)");
  std::printf("  range / whole-log ratio, p50: %.2f\n",
              percentile(ranged, 0.5) / std::max(1e-9, percentile(whole, 0.5)));
  return 0;
}
