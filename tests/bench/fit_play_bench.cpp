// `fit-play` on a one-hour log against `analyze` on it (goal: under 2x), both measured in
// this run, each in a child process so that its peak resident size is its own. The log:
// the one-hour synthetic match, or --log (e.g. a `sim match --duration 3600` recording,
// whose possessions give the fit its full work).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "analyzers/fit_play/fit_logs.h"
#include "analyzers/log_analysis.h"
#include "core/skills/config_io.h"
#include "skillscope_config.pb.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/child_measure.h"

namespace {
using namespace skillscope;
using bench::in_child;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fit-play benchmark"};
  double minutes = 60;
  std::string dir = "/tmp/skillscope-bench", log;
  app.add_option("--minutes", minutes, "Length of the synthetic log");
  app.add_option("--dir", dir, "Where the generated log is kept between runs");
  app.add_option("--log", log, "Measure this log instead of the synthetic one");
  CLI11_PARSE(app, argc, argv);
  const std::string path = log.empty() ? bench::synthetic_log(dir, minutes) : log;
  if (path.empty()) return 1;
  // `skillscope analyze`: every analyzer and the skills replay of every episode.
  const auto analyze = in_child([&] {
    analyzers::LogAnalysisOptions opt;
    opt.skills = skills::SkillsConfig::from_proto(skills::with_defaults(config::Config()).skills());
    auto a = analyzers::analyze_log(path, opt);
    return a ? a->result.frames : 0;
  });
  int spells = 0;
  const auto fit = in_child([&] {
    analyzers::fit_play::FitLogsOptions opt;
    auto f = analyzers::fit_play::fit_logs({path}, opt);
    std::uint64_t n = 0;
    if (f) {
      for (const auto& t : *f) n += static_cast<std::uint64_t>(t.spells);
    }
    return n;
  });
  spells = static_cast<int>(fit.count);
  std::printf("log: %s\n", path.c_str());
  std::printf("%-24s %8.2f s wall %8.2f s cpu  peak %7.1f MB  (%llu frames)\n", "analyze",
              analyze.seconds, analyze.cpu_seconds, analyze.peak_mb,
              static_cast<unsigned long long>(analyze.count));
  std::printf("%-24s %8.2f s wall %8.2f s cpu  peak %7.1f MB  (%d spells fitted)\n",
              "fit-play (both teams)", fit.seconds, fit.cpu_seconds, fit.peak_mb, spells);
  // CPU time is the figure on a shared machine; wall time beside it.
  std::printf("\nfit-play / analyze: %.2f cpu, %.2f wall (goal < 2)\n",
              fit.cpu_seconds / analyze.cpu_seconds, fit.seconds / analyze.seconds);
  return 0;
}
