// `analyze` of a one-hour synthetic log against reading it alone, and peak memory; each
// stage runs in a child process so that its peak resident size is its own.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "analyzers/log_analysis.h"
#include "core/log/log_reader.h"
#include "core/log/message_decoder.h"
#include "core/skills/config_io.h"
#include "core/world/world_stream.h"
#include "skillscope_config.pb.h"
#include "tests/bench/bench_logs.h"
#include "tests/bench/child_measure.h"

namespace {
using namespace skillscope;
using bench::in_child;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"analyze benchmark"};
  double minutes = 60;
  std::string dir = "/tmp/skillscope-bench";
  app.add_option("--minutes", minutes, "Length of the synthetic log");
  app.add_option("--dir", dir, "Where the generated log is kept between runs");
  CLI11_PARSE(app, argc, argv);
  const std::string path = bench::synthetic_log(dir, minutes);
  if (path.empty()) return 1;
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
  std::printf("%-34s %8.2f s  peak %7.1f MB  (%llu records)\n", "read + parse", read.seconds,
              read.peak_mb, static_cast<unsigned long long>(read.count));
  std::printf("%-34s %8.2f s  peak %7.1f MB  (%llu frames)\n", "world frames (fusion)",
              frames.seconds, frames.peak_mb, static_cast<unsigned long long>(frames.count));
  std::printf("%-34s %8.2f s  peak %7.1f MB  (%llu frames)\n", "analyze (all analyzers + skills)",
              full.seconds, full.peak_mb, static_cast<unsigned long long>(full.count));
  std::printf(
      "\nfusion / read: %.2f (goal <= 1.5)\nanalyze / read: %.2f (goal <= 1.5)\nanalyze peak "
      "memory: %.1f MB (goal < 300)\n",
      frames.seconds / read.seconds, full.seconds / read.seconds, full.peak_mb);
  return 0;
}
