// `compare` of the defaults against kick_only (no rollouts) on each benchmark log against
// `analyze` of the same log in the same run: medians of --runs, wall and CPU time (user and
// system), peak memory, each in a child process. Goal: compare / analyze <= 2.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "analyzers/compare/compare_run.h"
#include "analyzers/log_analysis.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/child_measure.h"

namespace {
using namespace skillscope;

void bench_log(const bench::BenchLog& log, int runs, unsigned jobs) {
  const auto defaults = skills::SkillsConfig::defaults();
  const auto analyze = bench::median_in_child(runs, [&] {
    analyzers::LogAnalysisOptions opt;
    opt.skills = defaults;
    auto a = analyzers::analyze_log(log.path, opt);
    return a ? a->result.frames : 0;
  });
  const auto compare = bench::median_in_child(runs, [&] {
    analyzers::CompareOptions opt;
    auto kick_only = defaults;
    kick_only.kick_only = true;  // docs/variants/kick_only.pbtxt
    opt.variants = {defaults, kick_only};
    opt.target_groups = {0, 0};  // they differ in skills.sda only, as `compare` groups them
    opt.jobs = jobs;
    auto c = analyzers::compare_log(log.path, opt);
    return c ? c->decisions[0] + c->decisions[1] : 0;
  });
  std::printf("\n[%s] %s (medians of %d)\n", log.name.c_str(), log.path.c_str(), runs);
  std::printf("  %-38s %7.2f s  cpu %7.2f s (sys %5.2f)  peak %7.1f MB  (%llu frames)\n",
              "analyze (all analyzers + skills)", analyze.seconds, analyze.cpu_seconds,
              analyze.sys_seconds, analyze.peak_mb, static_cast<unsigned long long>(analyze.count));
  std::printf("  %-38s %7.2f s  cpu %7.2f s (sys %5.2f)  peak %7.1f MB  (%llu decisions)\n",
              "compare defaults vs kick_only", compare.seconds, compare.cpu_seconds,
              compare.sys_seconds, compare.peak_mb, static_cast<unsigned long long>(compare.count));
  std::printf("  compare / analyze: %.2f wall (goal <= 2), %.2f cpu\n",
              compare.seconds / analyze.seconds, compare.cpu_seconds / analyze.cpu_seconds);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"compare benchmark"};
  bench::LogChoice choice;
  unsigned jobs = 1;
  bench::add_log_options(app, choice);
  app.add_option("--jobs", jobs, "compare's threads per variant");
  CLI11_PARSE(app, argc, argv);
  const auto logs = bench::bench_logs(choice);
  if (logs.empty()) return 1;
  for (const auto& log : logs) bench_log(log, choice.runs, jobs);
  return 0;
}
