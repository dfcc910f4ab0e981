// `analyze` of each benchmark log (the synthetic hour, the played hour, any --log) against
// `igzip -dc` of the same file and against reading or fusing it alone, measured in the
// same run: medians of --runs, wall and CPU time, peak memory. Each stage runs in a child
// process so that its time and peak resident size are its own.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "analyzers/log_analysis.h"
#include "core/log/log_reader.h"
#include "core/log/message_decoder.h"
#include "core/world/world_stream.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/child_measure.h"

namespace {
using namespace skillscope;
using bench::Measure;

void row(const char* what, const Measure& m, const char* unit) {
  std::printf("  %-34s %7.2f s  cpu %7.2f s  peak %7.1f MB  (%llu %s)\n", what, m.seconds,
              m.cpu_seconds, m.peak_mb, static_cast<unsigned long long>(m.count), unit);
}

void bench_log(const bench::BenchLog& log, int runs) {
  const std::string& path = log.path;
  const auto igzip = bench::command_in_child(runs, "igzip -dc '" + path + "' > /dev/null");
  const auto read = bench::median_in_child(runs, [&] {
    auto r = log::LogReader::open(path);
    log::MessageDecoder dec;
    std::uint64_t n = 0;
    while (auto rec = r->next()) n += dec.decode(*rec, path).ok();
    return n;
  });
  const auto frames = bench::median_in_child(runs, [&] {
    auto s = world::WorldStream::open(path, {});
    return s->for_each([](const world::WorldFrame&) {});
  });
  const auto full = bench::median_in_child(runs, [&] {
    analyzers::LogAnalysisOptions opt;
    opt.skills = skills::SkillsConfig::defaults();
    auto a = analyzers::analyze_log(path, opt);
    return a ? a->result.frames : 0;
  });
  std::printf("\n[%s] %s (medians of %d)\n", log.name.c_str(), path.c_str(), runs);
  if (igzip.count) row("igzip -dc", igzip, "ok");
  row("read + parse", read, "records");
  row("world frames (fusion)", frames, "frames");
  row("analyze (all analyzers + skills)", full, "frames");
  if (igzip.count)
    std::printf("  analyze / igzip -dc: %.2f wall (goal <= 1.3), %.2f cpu\n",
                full.seconds / igzip.seconds, full.cpu_seconds / igzip.cpu_seconds);
  else
    std::printf("  igzip is not installed: no analyze / igzip -dc figure\n");
  std::printf("  fusion / read: %.2f   analyze / read: %.2f (goal <= 1.5)\n",
              frames.seconds / read.seconds, full.seconds / read.seconds);
  std::printf("  analyze peak memory: %.1f MB (goal < 300)\n", full.peak_mb);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"analyze benchmark"};
  bench::LogChoice choice;
  bench::add_log_options(app, choice);
  CLI11_PARSE(app, argc, argv);
  const auto logs = bench::bench_logs(choice);
  if (logs.empty()) return 1;
  for (const auto& log : logs) bench_log(log, choice.runs);
  return 0;
}
