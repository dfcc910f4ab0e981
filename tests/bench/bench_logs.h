// The match logs the benchmarks read, generated once and kept between runs: the synthetic
// hour (make_synthetic_log's), the played hour (`sim match --duration 3600 --seed 7`), and
// any log given on the command line (--log, e.g. a Division A hour).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace skillscope::bench {

// `dir`/synthetic-<minutes>min.log.gz, written when missing; empty on failure.
std::string synthetic_log(const std::string& dir, double minutes);

// `dir`/played-<seconds>s-seed<seed>.log.gz (and its .truth.json), written when missing by
// the simulator as `skillscope sim match --duration <seconds> --seed <seed>` writes it, with
// the default configuration; empty on failure (the reason on standard error).
std::string played_log(const std::string& dir, double seconds, std::uint64_t seed);

// An uncompressed, indexed copy of `gz` beside it (written when missing).
std::string plain_copy(const std::string& gz);

struct BenchLog {
  std::string name;  // "synthetic", "played" or the given file's name
  std::string path;
};

// The benchmarks' shared options: which logs, where the generated ones are kept, and how
// many runs a figure is the median of.
struct LogChoice {
  double minutes = 60;  // the synthetic log's length
  double played_s = 3600;
  std::uint64_t played_seed = 7;
  std::string dir = "/tmp/skillscope-bench";
  std::vector<std::string> logs;  // --log, benchmarked after the generated ones
  bool synthetic = true, played = true;
  int runs = 3;
};

void add_log_options(CLI::App& app, LogChoice& choice);
// The generated logs that were asked for (written when missing) and the given ones; empty
// when one could not be made or a given one does not exist (said on standard error).
std::vector<BenchLog> bench_logs(const LogChoice& choice);

}  // namespace skillscope::bench
