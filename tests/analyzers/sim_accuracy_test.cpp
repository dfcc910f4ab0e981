// The analyzers on simulated matches with ground truth: kick detection, pass outcomes and
// observed skill against the skill the simulator executed, on freshly simulated matches
// (seeds 401-460) and on the committed sample logs. The analyzers' rules were worked out on
// development seeds (3-10, 22-25, 101-140) and the observed-skill model trained on seeds
// 1-200; seeds 401-460 played no part in either (docs/analyzers.md, Accuracy). Prints the
// figures, the confusion matrix of observed skill and every disagreement.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "analyzers/episode_tracker.h"
#include "analyzers/log_analysis.h"
#include "analyzers/table1.h"
#include "core/sim/match/match_runner.h"
#include "core/skills/config_io.h"
#include "skillscope_config.pb.h"
#include "tests/support/temp_dir.h"

namespace skillscope::analyzers {
namespace {

struct Figures {
  int truth_kicks = 0, detected = 0, matched = 0;  // truth_kicks: the observable ones
  int matched_observable = 0, unobservable = 0;
  int outcome_ok = 0, outcome_n = 0;
  int skill_ok = 0, skill_n = 0;
  int free_ok = 0, free_n = 0;           // episodes mostly uncontested (no opponent pressing)
  int set_ok = 0, set_n = 0;             // episodes of a set piece (free kick, kick-off)
  std::map<std::string, int> confusion;  // "executed->observed"
  std::map<bool, int> low_confidence;    // right or not -> labels of low confidence
};

std::string our_outcome_name(const std::string& truth) {
  if (truth == "out_touch_line" || truth == "out_goal_line" || truth == "goal" ||
      truth == "own_goal" || truth == "completed" || truth == "intercepted")
    return truth;
  return "other";
}

bool outcome_agrees(const std::string& truth, PassOutcome ours) {
  const std::string t = our_outcome_name(truth);
  const std::string o = to_string(ours);
  if (o == "shot_missed") return t == "out_goal_line" || t == "out_touch_line";
  return o == t;
}

// Regression floors (see the test).
constexpr double kFloorF1 = 0.94, kFloorOutcome = 0.89, kFloorSkill = 0.83;
// Per executed skill (K, AnotD, DR, DM): what the reported seeds 401-460 and the sample
// logs gave together on their one run (docs/analyzers.md), less a margin of 0.05; A-not-D's
// recall from the run with the smoothed ball (0.613, the model not retrained), less 0.05.
constexpr std::array<double, 4> kFloorSkillRecall = {0.80, 0.56, 0.89, 0.59};
constexpr std::array<double, 4> kFloorSkillPrecision = {0.78, 0.69, 0.89, 0.64};
constexpr double kFloorMacroF1 = 0.74;
// Division A's floors: its reported figures (seeds 401-420 and its sample log: F1 0.961,
// outcome 0.920, skill 0.826; docs/analyzers.md) minus a margin.
constexpr double kFloorF1DivisionA = 0.93, kFloorOutcomeDivisionA = 0.88,
                 kFloorSkillDivisionA = 0.78;
// The bar for the reported seeds: at least this many executed episodes of each skill.
constexpr int kMinExecutedPerSkill = 15;

constexpr std::int64_t kT0 = 1'767'225'600'000'000'000;  // the recorder's start time

world::TeamColor team_of(const nlohmann::json& r) {
  return r["team"] == "blue" ? world::TeamColor::kBlue : world::TeamColor::kYellow;
}

// One row of SKILLSCOPE_SIM_DUMP: the episode, its truth, the hand rules' label, the
// model's, its features, and the seconds each skill ran in it by the truth.
void dump_episode(const char* path, const std::string& name, const PossessionEpisode& ep,
                  const std::string& executed, const nlohmann::json& truth) {
  const bool fresh = !std::ifstream(path).good();
  std::ofstream out(path, std::ios::app);
  if (fresh) {
    out << "log,team,robot,start_s,end_s,executed,rules,model,confidence";
    for (const char* f : kSkillFeatureNames) out << ',' << f;
    out << ",t_K,t_AnotD,t_DR,t_DM\n";
  }
  out << '"' << name << "\"," << (ep.robot.team == world::TeamColor::kBlue ? "blue" : "yellow")
      << ',' << ep.robot.id << ',' << (ep.start.ns() - kT0) * 1e-9 << ','
      << (ep.end.ns() - kT0) * 1e-9 << ',' << executed << ','
      << to_string(EpisodeTracker::classify(ep, default_analyzer_config().observed)) << ','
      << to_string(ep.observed) << ',' << ep.confidence;
  for (double v : ep.features.v) out << ',' << v;
  std::map<std::string, double> mix;
  for (const auto& seg : truth["executed"]) {
    if (team_of(seg["robot"]) != ep.robot.team ||
        seg["robot"]["id"].get<std::uint32_t>() != ep.robot.id)
      continue;
    const double a = std::max<double>(seg["start_ns"].get<std::int64_t>(), ep.control_start.ns());
    const double b = std::min<double>(seg["end_ns"].get<std::int64_t>(), ep.end.ns());
    if (b > a) mix[seg["label"]] += (b - a) * 1e-9;
  }
  for (const char* l : {"K", "AnotD", "DR", "DM"}) out << ',' << mix[l];
  out << '\n';
}

// Scores the analysis of one simulated log against its ground truth; `name` labels the
// printed disagreements.
void score_log(const std::string& name, const std::string& log, const std::string& truth_path,
               Figures& fig) {
  std::ifstream in(truth_path);
  ASSERT_TRUE(in) << truth_path;
  const auto truth = nlohmann::json::parse(in);
  auto a = analyze_log(log, {});
  ASSERT_TRUE(a.ok()) << a.error().to_string();
  const auto& res = a->result;

  // Recall counts the kicks a camera can see: those that sent the ball 0.2 m or more
  // before anyone else touched it, or out of the field. A kick into a ball pinched against
  // another robot moves nothing (printed, but not counted).
  auto observable = [](const nlohmann::json& k) {
    const std::string o = k["outcome"];
    return k["length_m"].get<double>() >= 0.2 || o == "goal" || o == "own_goal" ||
           o == "out_touch_line" || o == "out_goal_line";
  };
  for (const auto& k : truth["kicks"]) fig.truth_kicks += observable(k) ? 1 : 0;
  for (const auto& k : truth["kicks"]) fig.unobservable += observable(k) ? 0 : 1;
  fig.detected += static_cast<int>(res.kicks.size());
  std::vector<bool> used(res.kicks.size(), false);
  for (const auto& k : truth["kicks"]) {
    const RobotId who{team_of(k["kicker"]), k["kicker"]["id"].get<std::uint32_t>()};
    const std::int64_t t = k["t_ns"];
    bool found = false;
    for (std::size_t i = 0; i < res.kicks.size(); ++i) {
      if (used[i] || !(res.kicks[i].kicker == who) ||
          std::abs(res.kicks[i].time.ns() - t) > 300'000'000)
        continue;
      used[i] = true;
      found = true;
      ++fig.matched;
      if (observable(k)) ++fig.matched_observable;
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
        std::printf("  %s: kick %s%u at %.2f s: outcome %s, analysed %s\n", name.c_str(),
                    who.team == world::TeamColor::kBlue ? "b" : "y", who.id, (t - kT0) * 1e-9,
                    k["outcome"].get<std::string>().c_str(), to_string(got));
      }
      break;
    }
    if (!found && observable(k)) {
      std::printf("  %s: kick %s%u at %.2f s (%.1f m/s) not detected\n", name.c_str(),
                  who.team == world::TeamColor::kBlue ? "b" : "y", who.id, (t - kT0) * 1e-9,
                  k["speed_mps"].get<double>());
    }
  }
  for (std::size_t i = 0; i < res.kicks.size(); ++i) {
    if (used[i]) continue;
    const auto& k = res.kicks[i];
    std::printf("  %s: detected kick %s%u at %.2f s (%.1f m/s) has no label\n", name.c_str(),
                k.kicker.team == world::TeamColor::kBlue ? "b" : "y", k.kicker.id,
                (k.time.ns() - kT0) * 1e-9, k.speed);
  }
  // Observed skill of each episode that ended in a kick against what the simulator's
  // kicker did with the ball before that kick (the truth's executed_skill).
  for (const auto& ep : res.episodes) {
    if (ep.end_reason != EpisodeEnd::kKicked) continue;
    const nlohmann::json* kick = nullptr;
    for (const auto& k : truth["kicks"]) {
      if (team_of(k["kicker"]) == ep.robot.team &&
          k["kicker"]["id"].get<std::uint32_t>() == ep.robot.id &&
          std::abs(k["t_ns"].get<std::int64_t>() - ep.end.ns()) <= 300'000'000)
        kick = &k;
    }
    if (!kick || (*kick)["executed_skill"].is_null())
      continue;  // no ball skill ran (a keeper's clearance)
    const std::string executed = (*kick)["executed_skill"];
    ++fig.skill_n;
    fig.skill_ok += executed == to_string(ep.observed);
    if (executed != to_string(ep.observed)) {
      std::printf("  %s: episode %s%u %.2f-%.2f s executed %s, observed %s\n", name.c_str(),
                  ep.robot.team == world::TeamColor::kBlue ? "b" : "y", ep.robot.id,
                  (ep.start.ns() - kT0) * 1e-9, (ep.end.ns() - kT0) * 1e-9, executed.c_str(),
                  to_string(ep.observed));
    }
    ++fig.confusion[executed + "->" + to_string(ep.observed)];
    if (is_low_confidence(ep)) ++fig.low_confidence[executed == to_string(ep.observed)];
    if (ep.set_piece) {
      ++fig.set_n;
      fig.set_ok += executed == to_string(ep.observed);
    }
    if (ep.contested_share < 0.5) {
      ++fig.free_n;
      fig.free_ok += executed == to_string(ep.observed);
    }
    // SKILLSCOPE_SIM_DUMP=FILE appends each scored episode's features (a CSV whose first
    // line names the columns), for scripts/train-skill-model.py and for working out rules on
    // development seeds.
    if (const char* dump = std::getenv("SKILLSCOPE_SIM_DUMP"))
      dump_episode(dump, name, ep, executed, truth);
  }
}

void score_seed(std::uint64_t seed, Figures& fig, sim::Division division = sim::Division::kB) {
  testing::TempDir dir;
  const std::string log = dir.file("m.log.gz"), truth_path = dir.file("m.truth.json");
  sim::MatchParams p;
  p.duration = 60;
  p.seed = seed;
  if (division == sim::Division::kA) {  // eleven a side under eight cameras
    p.division = division;
    p.field = sim::division_field(division);
    p.robots_per_team = sim::max_robots_per_team(division);
    p.recorder.cameras.count = 8;
  }
  const auto skills =
      skills::SkillsConfig::from_proto(skills::with_defaults(config::Config()).skills());
  auto run = sim::run_match(p, skills, log, truth_path);
  ASSERT_TRUE(run.ok()) << run.error().to_string();
  score_log("seed " + std::to_string(seed), log, truth_path, fig);
}

constexpr std::array<const char*, 4> kSkillNames = {"K", "AnotD", "DR", "DM"};

struct Rates {
  double precision = 0, recall = 0, f1 = 0, outcome = 0, skill = 0;
  // Observed skill per executed skill (kSkillNames' order), and the macro-F1 over the four.
  std::array<double, 4> skill_recall{}, skill_precision{};
  double macro_f1 = 0;
};

Rates report(const char* what, const Figures& fig) {
  Rates r;
  r.precision = fig.detected ? static_cast<double>(fig.matched) / fig.detected : 0;
  r.recall = fig.truth_kicks ? static_cast<double>(fig.matched_observable) / fig.truth_kicks : 0;
  r.f1 = r.precision + r.recall > 0 ? 2 * r.precision * r.recall / (r.precision + r.recall) : 0;
  r.outcome = fig.outcome_n ? static_cast<double>(fig.outcome_ok) / fig.outcome_n : 0;
  r.skill = fig.skill_n ? static_cast<double>(fig.skill_ok) / fig.skill_n : 0;
  std::printf(
      "%s: kicks %d labelled and seen (%d more moved no ball), %d detected, %d matched: precision "
      "%.3f "
      "recall %.3f F1 %.3f\n",
      what, fig.truth_kicks, fig.unobservable, fig.detected, fig.matched, r.precision, r.recall,
      r.f1);
  std::printf("%s: pass outcome accuracy %.3f (%d/%d); observed skill accuracy %.3f (%d/%d)\n",
              what, r.outcome, fig.outcome_ok, fig.outcome_n, r.skill, fig.skill_ok, fig.skill_n);
  const int fired = fig.truth_kicks + fig.unobservable;
  std::printf("%s: recall over every kick fired, seen or not, %.3f (%d/%d)\n", what,
              fired ? static_cast<double>(fig.matched) / fired : 0.0, fig.matched, fired);
  std::printf(
      "%s: observed skill accuracy on uncontested episodes %.3f (%d/%d), on contested ones %.3f "
      "(%d/%d)\n",
      what, fig.free_n ? static_cast<double>(fig.free_ok) / fig.free_n : 0.0, fig.free_ok,
      fig.free_n,
      fig.skill_n > fig.free_n
          ? static_cast<double>(fig.skill_ok - fig.free_ok) / (fig.skill_n - fig.free_n)
          : 0.0,
      fig.skill_ok - fig.free_ok, fig.skill_n - fig.free_n);
  std::printf("%s: observed skill accuracy in open play %.3f (%d/%d), at set pieces %.3f (%d/%d)\n",
              what,
              fig.skill_n > fig.set_n
                  ? static_cast<double>(fig.skill_ok - fig.set_ok) / (fig.skill_n - fig.set_n)
                  : 0.0,
              fig.skill_ok - fig.set_ok, fig.skill_n - fig.set_n,
              fig.set_n ? static_cast<double>(fig.set_ok) / fig.set_n : 0.0, fig.set_ok, fig.set_n);
  std::map<std::string, int> executed, observed;
  for (const auto& [k, n] : fig.confusion) {
    executed[k.substr(0, k.find("->"))] += n;
    observed[k.substr(k.find("->") + 2)] += n;
  }
  auto cell = [&](const std::string& e, const std::string& o) {
    const auto it = fig.confusion.find(e + "->" + o);
    return it == fig.confusion.end() ? 0 : it->second;
  };
  std::printf("%s: confusion, executed (rows) -> observed (columns):\n  %-6s", what, "");
  for (const char* o : kSkillNames) std::printf(" %6s", o);
  std::printf(" %6s\n", "none");
  for (const char* e : kSkillNames) {
    std::printf("  %-6s", e);
    for (const char* o : kSkillNames) std::printf(" %6d", cell(e, o));
    std::printf(" %6d\n", cell(e, "none"));
  }
  double f1_sum = 0;
  for (std::size_t i = 0; i < kSkillNames.size(); ++i) {
    const std::string k = kSkillNames[i];
    const int ok = cell(k, k), n = executed[k], seen = observed[k];
    r.skill_recall[i] = n ? static_cast<double>(ok) / n : 0.0;
    r.skill_precision[i] = seen ? static_cast<double>(ok) / seen : 0.0;
    const double f1 = r.skill_recall[i] + r.skill_precision[i] > 0
                          ? 2 * r.skill_recall[i] * r.skill_precision[i] /
                                (r.skill_recall[i] + r.skill_precision[i])
                          : 0.0;
    f1_sum += f1;
    std::printf("  %s: executed %d, observed %d, recall %.3f, precision %.3f, F1 %.3f\n", k.c_str(),
                n, seen, r.skill_recall[i], r.skill_precision[i], f1);
  }
  r.macro_f1 = f1_sum / kSkillNames.size();
  std::printf("%s: observed skill macro-F1 %.3f\n", what, r.macro_f1);
  int low = 0, low_ok = 0;
  for (const auto& [ok, n] : fig.low_confidence) {
    low += n;
    if (ok) low_ok += n;
  }
  std::printf("%s: labels of low confidence (under %.2f) %d of %d, right %d\n", what,
              kLowConfidence, low, fig.skill_n, low_ok);
  return r;
}

void add(Figures& to, const Figures& f) {
  to.truth_kicks += f.truth_kicks;
  to.detected += f.detected;
  to.matched += f.matched;
  to.matched_observable += f.matched_observable;
  to.unobservable += f.unobservable;
  to.outcome_ok += f.outcome_ok;
  to.outcome_n += f.outcome_n;
  to.skill_ok += f.skill_ok;
  to.skill_n += f.skill_n;
  to.free_ok += f.free_ok;
  to.free_n += f.free_n;
  to.set_ok += f.set_ok;
  to.set_n += f.set_n;
  for (const auto& [k, n] : f.confusion) to.confusion[k] += n;
  for (const auto& [k, n] : f.low_confidence) to.low_confidence[k] += n;
}

TEST(SimAccuracy, KicksPassesAndObservedSkillsOnSimulatedMatches) {
  // SKILLSCOPE_SIM_SEEDS="3 4" evaluates development seeds instead of the reported ones.
  const char* env = std::getenv("SKILLSCOPE_SIM_SEEDS");
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 401; s <= 460; ++s) seeds.push_back(s);
  if (env) {
    seeds.clear();
    std::istringstream in(env);
    for (std::uint64_t v; in >> v;) seeds.push_back(v);
  }
  Figures fresh, samples, all;
  for (std::uint64_t seed : seeds) score_seed(seed, fresh);
  if (!env) {
    for (const char* name : {"match_seed1", "match_seed2", "match_seed21"}) {
      const std::string base = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/" + name;
      score_log(name, base + ".log.gz", base + ".truth.json", samples);
    }
  }
  std::printf("fresh matches: seeds");
  for (auto s : seeds) std::printf(" %llu", static_cast<unsigned long long>(s));
  std::printf(", 60 s each\n");
  report("fresh matches", fresh);
  if (!env) report("sample_logs/", samples);
  add(all, fresh);
  add(all, samples);
  const Rates r = report("all", all);
  EXPECT_GT(all.truth_kicks, 10);
  // The goals are F1 0.95, pass outcome 0.90, observed skill 0.88, every skill's recall
  // and precision 0.80 and macro-F1 0.85 (issue 24), with at least 15 executed episodes of
  // each skill. Today, on seeds 401-460 and the sample logs together: see
  // docs/analyzers.md. The floors sit under those figures, with room for other CPUs,
  // whose libm may round differently and so play a different match.
  if (!env) {
    EXPECT_GE(r.f1, kFloorF1);
    EXPECT_GE(r.outcome, kFloorOutcome);
    EXPECT_GE(r.skill, kFloorSkill);
    std::map<std::string, int> executed;
    for (const auto& [k, n] : all.confusion) executed[k.substr(0, k.find("->"))] += n;
    for (const char* skill : {"K", "AnotD", "DR", "DM"})
      EXPECT_GE(executed[skill], kMinExecutedPerSkill) << skill;
    // Observed skill per skill: recall and precision, and the macro-F1 over the four.
    EXPECT_GE(r.macro_f1, kFloorMacroF1);
    for (std::size_t i = 0; i < kSkillNames.size(); ++i) {
      EXPECT_GE(r.skill_recall[i], kFloorSkillRecall[i]) << kSkillNames[i];
      EXPECT_GE(r.skill_precision[i], kFloorSkillPrecision[i]) << kSkillNames[i];
    }
  }
}

// Division A: eleven a side on 12 x 9 m under eight cameras (issue 25). The seeds reported
// here (401-420) were run once, after the division A simulation was done; it was worked on
// with seeds 301-304 (SKILLSCOPE_SIM_SEEDS_A="301 302"). The analyzers are the same as in
// division B: nothing was tuned on either set.
TEST(SimAccuracyDivisionA, KicksPassesAndObservedSkillsOnElevenASideMatches) {
  const char* env = std::getenv("SKILLSCOPE_SIM_SEEDS_A");
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = 401; s <= 420; ++s) seeds.push_back(s);
  if (env) {
    seeds.clear();
    std::istringstream in(env);
    for (std::uint64_t v; in >> v;) seeds.push_back(v);
  }
  Figures fresh, sample;
  for (std::uint64_t seed : seeds) score_seed(seed, fresh, sim::Division::kA);
  std::printf("division A: seeds");
  for (auto s : seeds) std::printf(" %llu", static_cast<unsigned long long>(s));
  std::printf(", 60 s each, 11 a side, 8 cameras\n");
  report("division A", fresh);
  const std::string base = std::string(SKILLSCOPE_SAMPLE_LOGS) + "/match_divA_seed31";
  score_log("match_divA_seed31", base + ".log.gz", base + ".truth.json", sample);
  report("sample_logs/match_divA_seed31", sample);
  Figures all;
  add(all, fresh);
  add(all, sample);
  const Rates r = report("division A, all", all);
  EXPECT_GT(all.truth_kicks, 10);
  if (!env) {
    EXPECT_GE(r.f1, kFloorF1DivisionA);
    EXPECT_GE(r.outcome, kFloorOutcomeDivisionA);
    EXPECT_GE(r.skill, kFloorSkillDivisionA);
  }
}

}  // namespace
}  // namespace skillscope::analyzers
