#include "tests/bench/bench_logs.h"

#include <filesystem>
#include <iostream>

#include "core/config/project_config.h"
#include "core/log/log_index.h"
#include "core/log/log_writer.h"
#include "core/sim/match/match_runner.h"
#include "tests/support/synthetic_match.h"

namespace skillscope::bench {

std::string synthetic_log(const std::string& dir, double minutes) {
  std::filesystem::create_directories(dir);
  const std::string path =
      dir + "/synthetic-" + std::to_string(static_cast<int>(minutes)) + "min.log.gz";
  if (std::filesystem::exists(path)) return path;
  std::cout << "generating " << path << " ...\n";
  auto w = log::LogWriter::create(path, log::Compression::kGzip);
  testing::SyntheticMatchOptions o;
  o.duration_s = minutes * 60;
  if (!w || !testing::write_synthetic_match(*w, o) || !w->close()) return {};
  return path;
}

std::string played_log(const std::string& dir, double seconds, std::uint64_t seed) {
  std::filesystem::create_directories(dir);
  const std::string stem = dir + "/played-" + std::to_string(static_cast<long>(seconds)) +
                           "s-seed" + std::to_string(seed);
  const std::string path = stem + ".log.gz";
  if (std::filesystem::exists(path)) return path;
  std::cout << "generating " << path << " (sim match, several minutes for an hour) ...\n";
  auto cfg = project::load_project_config("");
  if (!cfg) {
    std::cerr << cfg.error().to_string() << "\n";
    return {};
  }
  sim::MatchParams p = cfg->sim.match;
  p.duration = seconds;
  p.seed = seed;
  // Written under a temporary name, so that an interrupted run leaves no short log behind.
  const std::string part = stem + ".part.log.gz";
  auto r = sim::run_match(p, cfg->skills, cfg->skills, part, stem + ".truth.json");
  if (!r) {
    std::cerr << r.error().to_string() << "\n";
    return {};
  }
  std::filesystem::rename(part, path);
  return path;
}

std::string plain_copy(const std::string& gz) {
  const std::string path = gz.substr(0, gz.size() - 3);
  if (!std::filesystem::exists(path) && !log::write_indexed_copy(gz, path)) return {};
  return path;
}

void add_log_options(CLI::App& app, LogChoice& c) {
  app.add_option("--minutes", c.minutes, "Length of the synthetic log");
  app.add_option("--dir", c.dir, "Where the generated logs are kept between runs");
  app.add_option("--log", c.logs, "Also benchmark this log (repeatable)");
  app.add_flag("!--no-synthetic", c.synthetic, "Leave the synthetic log out");
  app.add_flag("!--no-played", c.played, "Leave the played (sim match) hour out");
  app.add_option("--played-seconds", c.played_s, "Length of the played log (sim match)");
  app.add_option("--runs", c.runs, "Runs per figure (the median is printed)")
      ->check(CLI::Range(1, 99));
}

std::vector<BenchLog> bench_logs(const LogChoice& c) {
  std::vector<BenchLog> out;
  if (c.synthetic) {
    const std::string p = synthetic_log(c.dir, c.minutes);
    if (p.empty()) return {};
    out.push_back({"synthetic", p});
  }
  if (c.played) {
    const std::string p = played_log(c.dir, c.played_s, c.played_seed);
    if (p.empty()) return {};
    out.push_back({"played", p});
  }
  for (const auto& p : c.logs) {
    if (!std::filesystem::is_regular_file(p)) {
      std::cerr << p << ": no such log\n";
      return {};
    }
    out.push_back({std::filesystem::path(p).filename().string(), p});
  }
  return out;
}

}  // namespace skillscope::bench
