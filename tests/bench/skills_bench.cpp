// Times one full decision per ball carrier (planner target, SDA, and the chosen skill
// with its ERRT) over varied realistic 6-against-6 frames; prints mean and p99.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <vector>

#include "core/skills/sda.h"
#include "core/skills/skills.h"
#include "core/skills/target.h"
#include "tests/support/random_frames.h"

using namespace skillscope;
using namespace skillscope::skills;

namespace {

struct Figures {
  double mean_us = 0, p50_us = 0, p99_us = 0, max_us = 0;
};

Figures figures(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  Figures f;
  for (double u : us) f.mean_us += u;
  f.mean_us /= static_cast<double>(us.size());
  f.p50_us = us[us.size() / 2];
  f.p99_us = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  f.max_us = us.back();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Skills decision benchmark"};
  int frames = 20000, rounds = 3;
  app.add_option("--frames", frames, "Distinct random frames")->check(CLI::PositiveNumber);
  app.add_option("--rounds", rounds, "Passes over the frames (the best round per frame counts)")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const SkillsConfig cfg = SkillsConfig::defaults();
  std::vector<world::WorldFrame> set;
  set.reserve(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) set.push_back(testing::random_match_frame(1000 + i, cfg, i));

  const PlannerTargets planner;
  std::vector<double> best(set.size(), 1e18);
  std::vector<double> samples;  // every timed decision of every round
  samples.reserve(set.size() * static_cast<std::size_t>(rounds));
  std::vector<Skill> chosen(set.size());
  std::map<Skill, std::vector<std::size_t>> by_skill;
  volatile double sink = 0;
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t i = 0; i < set.size(); ++i) {
      const world::WorldFrame& f = set[i];
      const world::RobotState& rho = f.robots.front();  // yellow 0, the carrier
      SkillState state;
      Rng rng = Rng::for_robot(cfg.seed, f.index, rho.team, rho.id);
      const auto t0 = std::chrono::steady_clock::now();
      const auto target = planner.target(f, rho, cfg);
      const auto d = decide(f, rho, *target, cfg);
      const SkillCommand c = run_skill(d->skill, f, rho, d->target.point, cfg, state, rng);
      const auto t1 = std::chrono::steady_clock::now();
      sink = sink + c.target_angle;
      const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
      samples.push_back(us);
      best[i] = std::min(best[i], us);
      chosen[i] = d->skill;
    }
  }
  for (std::size_t i = 0; i < set.size(); ++i) by_skill[chosen[i]].push_back(i);

  const Figures all = figures(samples);
  std::printf("skills decision benchmark: %d frames x %d rounds\n", frames, rounds);
  std::printf("per skill (best of the rounds per frame, to show the spread between skills):\n");
  std::printf("%-6s %7s %9s %9s %9s %9s\n", "skill", "frames", "mean_us", "p50_us", "p99_us",
              "max_us");
  for (const auto& [skill, idx] : by_skill) {
    std::vector<double> us;
    for (std::size_t i : idx) us.push_back(best[i]);
    const Figures f = figures(us);
    std::printf("%-6s %7zu %9.2f %9.2f %9.2f %9.2f\n", skill_name(skill), idx.size(), f.mean_us,
                f.p50_us, f.p99_us, f.max_us);
  }
  const Figures b = figures(best);
  std::printf("%-6s %7zu %9.2f %9.2f %9.2f %9.2f\n", "all", best.size(), b.mean_us, b.p50_us,
              b.p99_us, b.max_us);
  std::printf("every sample (%zu decisions): mean %.2f us, p50 %.2f us, p99 %.2f us, max %.2f us\n",
              samples.size(), all.mean_us, all.p50_us, all.p99_us, all.max_us);
  std::printf("goals: mean < 100 us: %s, p99 < 1000 us: %s\n", all.mean_us < 100 ? "met" : "MISSED",
              all.p99_us < 1000 ? "met" : "MISSED");
  return 0;
}
