// `skillscope analyze DIR --jobs N` over 20 logs (each benchmark log cut into 20 equal
// pieces, kept between runs) against `analyze` of the whole log on one core, same run:
// throughput per core (frames per second of wall time per core the run is pinned to, and
// frames per CPU second) and peak memory for several N, and over 5 of the logs to show
// that memory follows the jobs, not the logs. Medians of --runs, each in a child process.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/log/log_cut.h"
#include "core/log/log_summary.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/child_measure.h"

namespace {
using namespace skillscope;
namespace fs = std::filesystem;

constexpr int kPieces = 20;

// `dir` holding the 20 pieces of `log` (and a folder of the first 5), made when missing.
bool make_pieces(const std::string& log, const std::string& dir, const std::string& five) {
  if (fs::exists(dir + "/part-19.log.gz") && fs::exists(five + "/part-04.log.gz")) return true;
  auto s = log::summarize_log(log);
  if (!s) return false;
  const double span = s->duration().to_seconds() / kPieces;
  fs::create_directories(dir);
  fs::create_directories(five);
  for (int i = 0; i < kPieces; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/part-%02d.log.gz", i);
    log::CutOptions o;
    o.from_s = i * span;
    o.to_s = (i + 1) * span;
    if (!log::cut_log(log, dir + name, o)) return false;
    if (i < 5) fs::copy_file(dir + name, five + name, fs::copy_options::overwrite_existing);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"analyze --jobs benchmark"};
  bench::LogChoice choice;
  std::vector<unsigned> jobs = {1, 2, 4};
  bench::add_log_options(app, choice);
  app.add_option("--jobs", jobs, "The --jobs values to measure");
  CLI11_PARSE(app, argc, argv);
  const auto logs = bench::bench_logs(choice);
  if (logs.empty()) return 1;
  const std::string bin = SKILLSCOPE_BIN;
  for (const auto& log : logs) {
    const std::string dir = choice.dir + "/pieces-" + log.name;
    const std::string five = dir + "-first5";
    if (!make_pieces(log.path, dir, five)) {
      std::fprintf(stderr, "%s: cannot cut it into pieces\n", log.path.c_str());
      return 1;
    }
    const std::string db = choice.dir + "/jobs-bench.db";
    auto analyze = [&](const std::string& cpus, const std::string& what, unsigned n) {
      return bench::command_in_child(choice.runs, "rm -f '" + db + "'; taskset -c " + cpus + " '" +
                                                      bin + "' analyze '" + what + "' --db '" + db +
                                                      "' -q --jobs " + std::to_string(n) +
                                                      " > /dev/null");
    };
    // Records stand in for frames (the rates are compared, not read alone). The one log is
    // the whole benchmark log, so that both sides do the same work and pay the command's
    // fixed cost (configuration, database) once.
    std::uint64_t all_frames = 0;
    for (int i = 0; i < kPieces; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/part-%02d.log.gz", i);
      auto s = log::summarize_log(dir + name);
      all_frames += s ? s->records : 0;
    }
    const auto whole = log::summarize_log(log.path);
    const std::uint64_t one_frames = whole ? whole->records : 0;
    const auto one = analyze("0", log.path, 1);
    std::printf("\n[%s] 20 pieces of %s in %s (medians of %d; rates in records)\n",
                log.name.c_str(), log.path.c_str(), dir.c_str(), choice.runs);
    const double one_rate = one_frames / one.seconds, one_cpu_rate = one_frames / one.cpu_seconds;
    std::printf("  %-30s %7.2f s  cpu %7.2f s  peak %6.1f MB  %8.0f /s/core  %8.0f /cpu-s\n",
                "the whole log, one core", one.seconds, one.cpu_seconds, one.peak_mb, one_rate,
                one_cpu_rate);
    for (unsigned n : jobs) {
      const unsigned cores = std::min(n, 2u);
      const std::string cpus = cores == 1 ? "0" : "0,1";
      const auto all = analyze(cpus, dir, n);
      const auto some = analyze(cpus, five, n);
      const double rate = all_frames / all.seconds / cores;
      const double cpu_rate = all_frames / all.cpu_seconds;
      char what[64];
      std::snprintf(what, sizeof what, "20 logs, --jobs %u, %u core%s", n, cores,
                    cores > 1 ? "s" : "");
      std::printf(
          "  %-30s %7.2f s  cpu %7.2f s  peak %6.1f MB  %8.0f /s/core  %8.0f /cpu-s   "
          "per core %.2f x, per cpu-s %.2f x one log (goal >= 0.9); 5 logs: peak %.1f MB\n",
          what, all.seconds, all.cpu_seconds, all.peak_mb, rate, cpu_rate, rate / one_rate,
          cpu_rate / one_cpu_rate, some.peak_mb);
    }
  }
  return 0;
}
