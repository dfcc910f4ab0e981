// `compare` of two variants (the defaults and delta doubled) on a one-hour synthetic log
// against `analyze` of the same log in the same run; each in a child process so that its
// time and peak resident size are its own. Goal: compare / analyze < 2.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "analyzers/compare/compare_run.h"
#include "analyzers/log_analysis.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/child_measure.h"

namespace {
using namespace skillscope;
using bench::in_child;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"compare benchmark"};
  double minutes = 60;
  unsigned jobs = 1;
  std::string dir = "/tmp/skillscope-bench";
  app.add_option("--minutes", minutes, "Length of the synthetic log");
  app.add_option("--jobs", jobs, "compare's threads per variant");
  app.add_option("--dir", dir, "Where the generated log is kept between runs");
  CLI11_PARSE(app, argc, argv);
  const std::string path = bench::synthetic_log(dir, minutes);
  if (path.empty()) return 1;
  const auto defaults = skills::SkillsConfig::defaults();
  const auto analyze = in_child([&] {
    analyzers::LogAnalysisOptions opt;
    opt.skills = defaults;
    auto a = analyzers::analyze_log(path, opt);
    return a ? a->result.frames : 0;
  });
  const auto compare = in_child([&] {
    analyzers::CompareOptions opt;
    auto variant = defaults;
    variant.delta = 2 * defaults.delta;
    opt.variants = {defaults, variant};
    opt.target_groups = {0, 0};  // they differ in skills.sda only, as `compare` groups them
    opt.jobs = jobs;
    auto c = analyzers::compare_log(path, opt);
    return c ? c->decisions[0] + c->decisions[1] : 0;
  });
  std::printf("%-36s %8.2f s  cpu %7.2f s  peak %7.1f MB  (%llu frames)\n",
              "analyze (all analyzers + skills)", analyze.seconds, analyze.cpu_seconds,
              analyze.peak_mb, static_cast<unsigned long long>(analyze.count));
  std::printf("%-36s %8.2f s  cpu %7.2f s  peak %7.1f MB  (%llu decisions)\n",
              "compare (2 variants, no rollouts)", compare.seconds, compare.cpu_seconds,
              compare.peak_mb, static_cast<unsigned long long>(compare.count));
  std::printf("\ncompare / analyze: %.2f wall (goal < 2), %.2f cpu\n",
              compare.seconds / analyze.seconds, compare.cpu_seconds / analyze.cpu_seconds);
  return 0;
}
