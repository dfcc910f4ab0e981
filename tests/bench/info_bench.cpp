// `info` (summarize_log: every record read, decoded and counted) on a 20-minute gzip log
// against `igzip -dc` of the same file, in the same run: the synthetic and the played
// 20 minutes (sim match --duration 1200 --seed 7) and any --log; medians of --runs, each
// in a child process. Goal: info / igzip -dc <= 1.2.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "core/log/log_summary.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/child_measure.h"

int main(int argc, char** argv) {
  using namespace skillscope;
  CLI::App app{"info benchmark"};
  bench::LogChoice choice;
  choice.minutes = 20;
  choice.played_s = 1200;
  bench::add_log_options(app, choice);
  CLI11_PARSE(app, argc, argv);
  const auto logs = bench::bench_logs(choice);
  if (logs.empty()) return 1;
  for (const auto& log : logs) {
    const auto igzip =
        bench::command_in_child(choice.runs, "igzip -dc '" + log.path + "' > /dev/null");
    const auto info = bench::median_in_child(choice.runs, [&] {
      auto s = log::summarize_log(log.path);
      return s ? s->records : 0;
    });
    std::printf("\n[%s] %s (medians of %d)\n", log.name.c_str(), log.path.c_str(), choice.runs);
    std::printf("  %-12s %7.3f s  cpu %7.3f s\n", "igzip -dc", igzip.seconds, igzip.cpu_seconds);
    std::printf("  %-12s %7.3f s  cpu %7.3f s  peak %6.1f MB  (%llu records)\n", "info",
                info.seconds, info.cpu_seconds, info.peak_mb,
                static_cast<unsigned long long>(info.count));
    if (igzip.count)
      std::printf("  info / igzip -dc: %.2f wall (goal <= 1.2), %.2f cpu\n",
                  info.seconds / igzip.seconds, info.cpu_seconds / igzip.cpu_seconds);
  }
  return 0;
}
