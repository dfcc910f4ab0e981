// The replay engine on each benchmark log (the synthetic and the played hour, any --log;
// gzip and an indexed plain copy): time to the first frame,
// time until every lane is complete against `analyze` of the same log, seek latency
// (p50 / p99 / max, while indexing and after), the longest time a GUI-thread call waits
// on the workers, and peak memory. Each stage runs in a child process.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "analyzers/log_analysis.h"
#include "analyzers/replay/frame_view.h"
#include "analyzers/replay/replay_options.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/percentile.h"
#include "tests/bench/child_measure.h"

namespace {

using namespace skillscope;
using bench::percentile;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct SessionFigures {
  double first_frame_ms = 0, frames_s = 0, lanes_s = 0, stall_max_ms = 0;
  std::vector<double> seeks_indexing, seeks_after;
  double cache_mb = 0;
};

// What the GUI does per seek: find the frame for a time and build its view.
double timed_seek(const replay::ReplaySession& s, double t, replay::FrameView& view) {
  const auto t0 = Clock::now();
  if (auto i = s.index_at(t)) replay::frame_view(s, *i, view);
  return ms_since(t0);
}

bool g_decisions = true, g_analysis = true;

SessionFigures run_session(const std::string& path) {
  SessionFigures f;
  auto opts = replay::options_from_config("");
  opts->decisions = g_decisions;
  opts->analysis = g_analysis;
  const auto t0 = Clock::now();
  auto s = replay::ReplaySession::open(path, *opts);
  if (!s) std::exit(1);
  (*s)->start();
  (*s)->wait_first_frame();
  f.first_frame_ms = ms_since(t0);
  std::mt19937_64 rng(1);
  replay::FrameView view;
  // A GUI thread's life while indexing: poll progress and lanes, seek, at about 60 Hz.
  while (!(*s)->progress().all_done()) {
    const auto c0 = Clock::now();
    const auto p = (*s)->progress();
    const auto lanes = (*s)->lanes();
    const double indexed = (*s)->t_rel((*s)->frame_count() - 1);
    f.seeks_indexing.push_back(
        timed_seek(**s, static_cast<double>(rng() % 1000) / 1000.0 * indexed, view));
    f.stall_max_ms = std::max(f.stall_max_ms, ms_since(c0));
    if (p.frames_done && f.frames_s == 0) f.frames_s = ms_since(t0) / 1000;
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  }
  f.lanes_s = ms_since(t0) / 1000;
  if (f.frames_s == 0) f.frames_s = f.lanes_s;
  const double log_s = (*s)->t_rel((*s)->frame_count() - 1);
  for (int k = 0; k < 2000; ++k) {
    f.seeks_after.push_back(
        timed_seek(**s, static_cast<double>(rng() % 100000) / 100000.0 * log_s, view));
  }
  f.cache_mb = static_cast<double>((*s)->memory_bytes()) / 1e6;
  return f;
}

void report(const char* name, const std::string& path, double analyze_s) {
  // The child writes its figures to a pipe-free temporary file: simpler than a protocol.
  const std::string out = path + ".replay-figures";
  const auto m = bench::in_child([&] {
    const SessionFigures f = run_session(path);
    FILE* fp = std::fopen(out.c_str(), "w");
    std::fprintf(fp, "%f %f %f %f %f %f %f %f %f %f\n", f.first_frame_ms, f.frames_s, f.lanes_s,
                 f.stall_max_ms, percentile(f.seeks_indexing, 0.5),
                 percentile(f.seeks_indexing, 0.99), percentile(f.seeks_after, 0.5),
                 percentile(f.seeks_after, 0.99),
                 *std::max_element(f.seeks_after.begin(), f.seeks_after.end()), f.cache_mb);
    std::fclose(fp);
    return std::uint64_t{1};
  });
  double v[10] = {};
  FILE* fp = std::fopen(out.c_str(), "r");
  if (!fp || std::fscanf(fp, "%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3],
                         &v[4], &v[5], &v[6], &v[7], &v[8], &v[9]) != 10) {
    std::printf("%s: the replay child failed\n", name);
    return;
  }
  std::fclose(fp);
  std::printf("\n[%s] %s\n", name, path.c_str());
  std::printf("  first frame            %8.1f ms   (goal < 500)\n", v[0]);
  std::printf("  frames indexed         %8.2f s\n", v[1]);
  std::printf("  every lane complete    %8.2f s    = %.2f x analyze (goal <= 1.5)\n", v[2],
              v[2] / analyze_s);
  std::printf("  longest GUI-thread call while indexing %6.2f ms (goal < 20)\n", v[3]);
  std::printf("  seek while indexing    p50 %6.3f ms  p99 %6.3f ms\n", v[4], v[5]);
  std::printf("  seek after             p50 %6.3f ms  p99 %6.3f ms  max %6.3f ms (goal p99 < 50)\n",
              v[6], v[7], v[8]);
  std::printf("  frame cache + decisions %7.1f MB;  process peak %7.1f MB (goal < 1024)\n", v[9],
              m.peak_mb);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"replay benchmark"};
  bench::LogChoice choice;
  bench::add_log_options(app, choice);
  bool no_decisions = false, no_analysis = false, gzip_only = false;
  app.add_flag("--no-decisions", no_decisions, "Leave the SDA worker out (to see what it costs)");
  app.add_flag("--no-analysis", no_analysis, "Leave the analyzers out");
  app.add_flag("--gzip-only", gzip_only, "Only the gzip logs");
  CLI11_PARSE(app, argc, argv);
  g_decisions = !no_decisions;
  g_analysis = !no_analysis;
  const auto logs = bench::bench_logs(choice);
  if (logs.empty()) return 1;
  for (const auto& log : logs) {
    const auto analyze = bench::median_in_child(choice.runs, [&] {
      auto opts = replay::options_from_config("");
      analyzers::LogAnalysisOptions o;
      o.config = opts->analyzers;
      o.skills = opts->skills;
      auto a = analyzers::analyze_log(log.path, o);
      return a ? a->result.frames : 0;
    });
    std::printf(
        "\n==== %s: analyze (baseline, same log, median of %d) %6.2f s  cpu %6.2f s  "
        "peak %6.1f MB  (%llu frames)\n",
        log.name.c_str(), choice.runs, analyze.seconds, analyze.cpu_seconds, analyze.peak_mb,
        static_cast<unsigned long long>(analyze.count));
    report("gzip", log.path, analyze.seconds);
    if (gzip_only) continue;
    const std::string plain = bench::plain_copy(log.path);
    if (plain.empty()) return 1;
    report("plain", plain, analyze.seconds);
  }
  return 0;
}
