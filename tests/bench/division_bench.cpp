// Twelve robots against twenty-two: fusion, `analyze` and `decisions` (the SDA on every
// carrier frame) on a division B sample log (6 v 6) and the division A one (11 v 11), per
// second of log, with the ratio A / B measured in the same run. Best of --rounds.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "analyzers/log_analysis.h"
#include "core/skills/config_io.h"
#include "core/skills/decision_run.h"
#include "core/skills/target.h"
#include "core/world/world_stream.h"
#include "skillscope_config.pb.h"

namespace {
using namespace skillscope;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Figures {
  double log_s = 0, fusion_s = 1e9, analyze_s = 1e9, decisions_s = 1e9;
  std::uint64_t frames = 0, rows = 0;
  std::size_t robots = 0;
};

Figures measure(const std::string& path, int rounds) {
  Figures f;
  const auto skills =
      skills::SkillsConfig::from_proto(skills::with_defaults(config::Config()).skills());
  for (int r = 0; r < rounds; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    auto s = world::WorldStream::open(path, {});
    if (!s) return f;
    double first = -1, last = 0;
    f.frames = s->for_each([&](const world::WorldFrame& w) {
      if (first < 0) first = w.time.to_seconds();
      last = w.time.to_seconds();
      f.robots = std::max(f.robots, w.robots.size());
    });
    f.fusion_s = std::min(f.fusion_s, seconds_since(t0));
    f.log_s = last - first;

    t0 = std::chrono::steady_clock::now();
    analyzers::LogAnalysisOptions opt;
    opt.skills = skills;
    auto a = analyzers::analyze_log(path, opt);
    if (!a) return f;
    f.analyze_s = std::min(f.analyze_s, seconds_since(t0));

    t0 = std::chrono::steady_clock::now();
    auto ds = world::WorldStream::open(path, {});
    if (!ds) return f;
    world::WorldStream& stream = *ds;
    skills::DecisionRunOptions dopt;
    dopt.jobs = 1;
    dopt.origin = [&stream](const world::WorldFrame& w) {
      return stream.first_record_time().value_or(w.time);
    };
    skills::FrameSource source = [&stream](world::WorldFrame& out) {
      auto w = stream.next();
      if (!w) return false;
      out = std::move(*w);
      return true;
    };
    const skills::PlannerTargets targets;
    const auto stats = skills::run_decisions(source, targets, skills, dopt, [](const auto&) {});
    f.decisions_s = std::min(f.decisions_s, seconds_since(t0));
    f.rows = stats.rows;
  }
  return f;
}

void print(const char* name, const std::string& path, const Figures& f) {
  std::printf("%s: %s\n  %zu robots, %.1f s of log, %llu frames, %llu decisions\n", name,
              path.c_str(), f.robots, f.log_s, static_cast<unsigned long long>(f.frames),
              static_cast<unsigned long long>(f.rows));
  std::printf("  fusion    %7.3f s  (%6.2f ms per s of log)\n", f.fusion_s,
              1e3 * f.fusion_s / f.log_s);
  std::printf("  analyze   %7.3f s  (%6.2f ms per s of log)\n", f.analyze_s,
              1e3 * f.analyze_s / f.log_s);
  std::printf("  decisions %7.3f s  (%6.2f ms per s of log, %.1f us per decision)\n", f.decisions_s,
              1e3 * f.decisions_s / f.log_s,
              f.rows ? 1e6 * f.decisions_s / static_cast<double>(f.rows) : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"division A (22 robots) against division B (12 robots) benchmark"};
  std::string b = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_seed1.log.gz";
  std::string a = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_divA_seed31.log.gz";
  int rounds = 3;
  app.add_option("--b", b, "The 12-robot log");
  app.add_option("--a", a, "The 22-robot log");
  app.add_option("--rounds", rounds, "Runs of each stage; the best counts")
      ->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);
  const Figures fb = measure(b, rounds), fa = measure(a, rounds);
  if (fb.frames == 0 || fa.frames == 0 || !(fb.log_s > 0) || !(fa.log_s > 0)) {
    std::fprintf(stderr, "division_bench: a log could not be read\n");
    return 1;
  }
  print("division B", b, fb);
  print("division A", a, fa);
  auto ratio = [](double ta, double la, double tb, double lb) { return (ta / la) / (tb / lb); };
  std::printf("\nA / B per second of log: fusion %.2f, analyze %.2f, decisions %.2f\n",
              ratio(fa.fusion_s, fa.log_s, fb.fusion_s, fb.log_s),
              ratio(fa.analyze_s, fa.log_s, fb.analyze_s, fb.log_s),
              ratio(fa.decisions_s, fa.log_s, fb.decisions_s, fb.log_s));
  return 0;
}
