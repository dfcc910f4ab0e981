// `analyze` of a one-hour synthetic log against reading it alone, and peak memory; each
// stage runs in a child process so that its peak resident size is its own.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analyzers/log_analysis.h"
#include "core/log/log_reader.h"
#include "core/log/log_writer.h"
#include "core/log/message_decoder.h"
#include "core/skills/config_io.h"
#include "core/world/world_stream.h"
#include "skillscope_config.pb.h"
#include "tests/support/synthetic_match.h"

namespace {
using namespace skillscope;
using Clock = std::chrono::steady_clock;

struct Measure {
  double seconds = 0;
  double peak_mb = 0;
  std::uint64_t count = 0;
};

// Runs `work` in a child; returns its wall time, peak RSS and the count it reports.
template <typename F>
Measure in_child(F work) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const std::uint64_t n = work();
    if (write(fds[1], &n, sizeof n) != sizeof n) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  Measure m;
  if (read(fds[0], &m.count, sizeof m.count) != sizeof m.count) m.count = 0;
  close(fds[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  m.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  m.peak_mb = ru.ru_maxrss / 1024.0;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"analyze benchmark"};
  double minutes = 60;
  std::string dir = "/tmp/skillscope-bench";
  app.add_option("--minutes", minutes, "Length of the synthetic log");
  app.add_option("--dir", dir, "Where the generated log is kept between runs");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/synthetic-" + std::to_string(static_cast<int>(minutes)) + "min.log.gz";
  if (!std::filesystem::exists(path)) {
    std::cout << "generating " << path << " ...\n";
    auto w = log::LogWriter::create(path, log::Compression::kGzip);
    testing::SyntheticMatchOptions o;
    o.duration_s = minutes * 60;
    if (!w || !testing::write_synthetic_match(*w, o) || !w->close()) return 1;
  }
  const auto read = in_child([&] {
    auto r = log::LogReader::open(path);
    log::MessageDecoder dec;
    std::uint64_t n = 0;
    while (auto rec = r->next()) n += dec.decode(*rec, path).ok();
    return n;
  });
  const auto frames = in_child([&] {
    auto s = world::WorldStream::open(path, {});
    return s->for_each([](const world::WorldFrame&) {});
  });
  const auto full = in_child([&] {
    analyzers::LogAnalysisOptions opt;
    opt.skills = skills::SkillsConfig::from_proto(skills::with_defaults(config::Config()).skills());
    auto a = analyzers::analyze_log(path, opt);
    return a ? a->result.frames : 0;
  });
  std::printf("%-34s %8.2f s  peak %7.1f MB  (%llu records)\n", "read + parse", read.seconds, read.peak_mb,
              static_cast<unsigned long long>(read.count));
  std::printf("%-34s %8.2f s  peak %7.1f MB  (%llu frames)\n", "world frames (fusion)", frames.seconds, frames.peak_mb,
              static_cast<unsigned long long>(frames.count));
  std::printf("%-34s %8.2f s  peak %7.1f MB  (%llu frames)\n", "analyze (all analyzers + skills)", full.seconds,
              full.peak_mb, static_cast<unsigned long long>(full.count));
  std::printf("\nfusion / read: %.2f (goal <= 1.5)\nanalyze / read: %.2f (goal <= 1.5)\nanalyze peak memory: %.1f MB (goal < 300)\n",
              frames.seconds / read.seconds, full.seconds / read.seconds, full.peak_mb);
  return 0;
}
