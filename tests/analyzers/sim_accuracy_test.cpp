// The analyzers on simulated matches with ground truth: kick detection, pass outcomes and
// observed skill against the skill the simulator executed. Seeds 11-13 were never looked
// at while the analyzers' thresholds were chosen. Prints the figures.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "analyzers/log_analysis.h"
#include "core/sim/match/match_runner.h"
#include "core/skills/config_io.h"
#include "skillscope_config.pb.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers {
namespace {

struct Figures {
  int truth_kicks = 0, detected = 0, matched = 0;
  int outcome_ok = 0, outcome_n = 0;
  int skill_ok = 0, skill_n = 0;
  std::map<std::string, int> confusion;  // "executed->observed"
};

std::string our_outcome_name(const std::string& truth) {
  if (truth == "out_touch_line" || truth == "out_goal_line" || truth == "goal" || truth == "own_goal" ||
      truth == "completed" || truth == "intercepted")
    return truth;
  return "other";
}

bool outcome_agrees(const std::string& truth, PassOutcome ours) {
  const std::string t = our_outcome_name(truth);
  const std::string o = to_string(ours);
  if (o == "shot_missed") return t == "out_goal_line" || t == "out_touch_line";
  return o == t;
}

constexpr std::int64_t kT0 = 1'767'225'600'000'000'000;  // the recorder's start time

world::TeamColor team_of(const nlohmann::json& r) {
  return r["team"] == "blue" ? world::TeamColor::kBlue : world::TeamColor::kYellow;
}

void score_match(std::uint64_t seed, Figures& fig) {
  testing::TempDir dir;
  const std::string log = dir.file("m.log.gz"), truth_path = dir.file("m.truth.json");
  sim::MatchParams p;
  p.duration = 60;
  p.seed = seed;
  const auto skills = skills::SkillsConfig::from_proto(skills::with_defaults(config::Config()).skills());
  auto run = sim::run_match(p, skills, log, truth_path);
  ASSERT_TRUE(run.ok()) << run.error().to_string();
  std::ifstream in(truth_path);
  const auto truth = nlohmann::json::parse(in);
  auto a = analyze_log(log, {});
  ASSERT_TRUE(a.ok()) << a.error().to_string();
  const auto& res = a->result;

  fig.truth_kicks += static_cast<int>(truth["kicks"].size());
  fig.detected += static_cast<int>(res.kicks.size());
  std::vector<bool> used(res.kicks.size(), false);
  for (const auto& k : truth["kicks"]) {
    const RobotRef who{team_of(k["kicker"]), k["kicker"]["id"].get<std::uint32_t>()};
    const std::int64_t t = k["t_ns"];
    bool found = false;
    for (std::size_t i = 0; i < res.kicks.size(); ++i) {
      if (used[i] || !(res.kicks[i].kicker == who) || std::abs(res.kicks[i].time.ns() - t) > 300'000'000) continue;
      used[i] = true;
      found = true;
      ++fig.matched;
      const PassEvent* pass = nullptr;
      for (const auto& ps : res.passes)
        if (ps.kick.time == res.kicks[i].time) pass = &ps;
      // Pass outcomes are judged as the analyzers define a pass: a touch shorter than
      // 0.3 m that stayed on the field is no pass.
      const std::string label = k["outcome"];
      const bool left = label == "goal" || label == "out_touch_line" || label == "out_goal_line";
      if (k["length_m"].get<double>() < 0.3 && !left) break;
      ++fig.outcome_n;
      const PassOutcome got = pass ? pass->outcome : PassOutcome::kOther;
      if (outcome_agrees(k["outcome"], got)) {
        ++fig.outcome_ok;
      } else {
        std::printf("  seed %llu: kick %s%u at %.2f s: outcome %s, analysed %s\n", static_cast<unsigned long long>(seed),
                    who.team == world::TeamColor::kBlue ? "b" : "y", who.id, (t - kT0) * 1e-9,
                    k["outcome"].get<std::string>().c_str(), to_string(got));
      }
      break;
    }
    if (!found) {
      std::printf("  seed %llu: kick %s%u at %.2f s (%.1f m/s) not detected\n", static_cast<unsigned long long>(seed),
                  who.team == world::TeamColor::kBlue ? "b" : "y", who.id, (t - kT0) * 1e-9,
                  k["speed_mps"].get<double>());
    }
  }
  for (std::size_t i = 0; i < res.kicks.size(); ++i) {
    if (used[i]) continue;
    const auto& k = res.kicks[i];
    std::printf("  seed %llu: detected kick %s%u at %.2f s (%.1f m/s) has no label\n", static_cast<unsigned long long>(seed),
                k.kicker.team == world::TeamColor::kBlue ? "b" : "y", k.kicker.id, (k.time.ns() - kT0) * 1e-9, k.speed);
  }
  // Observed skill of each episode that ended in a kick against what the simulator's
  // kicker did with the ball before that kick (the truth's executed_skill).
  for (const auto& ep : res.episodes) {
    if (ep.end_reason != EpisodeEnd::kKicked || ep.set_piece) continue;
    const nlohmann::json* kick = nullptr;
    for (const auto& k : truth["kicks"]) {
      if (team_of(k["kicker"]) == ep.robot.team && k["kicker"]["id"].get<std::uint32_t>() == ep.robot.id &&
          std::abs(k["t_ns"].get<std::int64_t>() - ep.end.ns()) <= 300'000'000)
        kick = &k;
    }
    if (!kick || (*kick)["executed_skill"].is_null()) continue;  // no ball skill ran (a keeper's clearance)
    const std::string executed = (*kick)["executed_skill"];
    ++fig.skill_n;
    fig.skill_ok += executed == to_string(ep.observed);
    if (executed != to_string(ep.observed)) {
      std::printf("  seed %llu: episode %s%u %.2f-%.2f s executed %s, observed %s\n", static_cast<unsigned long long>(seed),
                  ep.robot.team == world::TeamColor::kBlue ? "b" : "y", ep.robot.id, (ep.start.ns() - kT0) * 1e-9,
                  (ep.end.ns() - kT0) * 1e-9, executed.c_str(), to_string(ep.observed));
    }
    ++fig.confusion[executed + "->" + to_string(ep.observed)];
  }
}

TEST(SimAccuracy, KicksPassesAndObservedSkillsOnSimulatedMatches) {
  Figures fig;
  // SKILLSCOPE_SIM_SEEDS="1 2" evaluates development seeds instead of the reported ones.
  std::vector<std::uint64_t> seeds = {11, 12, 13};
  if (const char* env = std::getenv("SKILLSCOPE_SIM_SEEDS")) {
    seeds.clear();
    std::istringstream in(env);
    for (std::uint64_t v; in >> v;) seeds.push_back(v);
  }
  for (std::uint64_t seed : seeds) score_match(seed, fig);
  const double precision = fig.detected ? static_cast<double>(fig.matched) / fig.detected : 0;
  const double recall = fig.truth_kicks ? static_cast<double>(fig.matched) / fig.truth_kicks : 0;
  const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0;
  const double outcome = fig.outcome_n ? static_cast<double>(fig.outcome_ok) / fig.outcome_n : 0;
  const double skill = fig.skill_n ? static_cast<double>(fig.skill_ok) / fig.skill_n : 0;
  std::printf("sim matches (%zu seeds, 60 s each): kicks %d labelled, %d detected, %d matched: precision %.3f recall %.3f F1 %.3f\n",
              seeds.size(), fig.truth_kicks, fig.detected, fig.matched, precision, recall, f1);
  std::printf("sim matches: pass outcome accuracy %.3f (%d/%d); observed skill accuracy %.3f (%d/%d)\n", outcome,
              fig.outcome_ok, fig.outcome_n, skill, fig.skill_ok, fig.skill_n);
  for (const auto& [k, n] : fig.confusion) std::printf("  executed->observed %s: %d\n", k.c_str(), n);
  EXPECT_GT(fig.truth_kicks, 10);
  // Regression floors under today's figures on the reported seeds (with room for other
  // CPUs, whose libm may round differently and so play a different match); the issue's
  // goals (F1 0.95, outcome 0.90, observed 0.80) are not met yet and are not asserted.
  if (std::getenv("SKILLSCOPE_SIM_SEEDS") == nullptr) {
    EXPECT_GE(f1, 0.85);
    EXPECT_GE(outcome, 0.75);
    EXPECT_GE(skill, 0.45);
  }
}

}  // namespace
}  // namespace skillscope::analyzers
