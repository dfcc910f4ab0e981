// The analyzers on a log no one on the team made: the grSim recording in shared/data,
// against its labels. Prints the figures; asserts the goals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analyzers/log_analysis.h"

namespace skillscope::analyzers {
namespace {

const std::string kDir = SKILLSCOPE_SHARED_DATA;

std::optional<RobotId> robot_of(const nlohmann::json& j) {
  if (!j.is_object()) return std::nullopt;
  return RobotId{j["team"] == "blue" ? world::TeamColor::kBlue : world::TeamColor::kYellow,
                 j["id"].get<std::uint32_t>()};
}

// The label's result in our vocabulary.
PassOutcome expected_outcome(const nlohmann::json& kick) {
  const auto& o = kick["outcome"];
  const std::string r = o["result"];
  const bool shot = kick["kind"] == "shot";
  if (r == "received" || r == "teammate_other_than_intended") return PassOutcome::kCompleted;
  if (r == "intercepted" || r == "blocked_or_saved") return PassOutcome::kIntercepted;
  if (r == "goal") return PassOutcome::kGoal;
  if (r == "out_of_field") {
    if (shot) return PassOutcome::kShotMissed;
    return o.value("line", "") == "touch_line" ? PassOutcome::kOutTouchLine
                                               : PassOutcome::kOutGoalLine;
  }
  return PassOutcome::kOther;
}

struct Fixture {
  nlohmann::json truth;
  LogAnalysis analysis;
};

const Fixture* load() {
  static std::optional<Fixture> f;
  static bool tried = false;
  if (tried) return f ? &*f : nullptr;
  tried = true;
  std::ifstream in(kDir + "/grsim_divB_s1_seed11.groundtruth.json");
  if (!in) return nullptr;
  Fixture fx;
  fx.truth = nlohmann::json::parse(in);
  auto a = analyze_log(kDir + "/grsim_divB_s1_seed11.log.gz", {});
  if (!a) {
    ADD_FAILURE() << a.error().to_string();
    return nullptr;
  }
  fx.analysis = std::move(a.value());
  f = std::move(fx);
  return &*f;
}

TEST(GrSimAccuracy, KicksPassesAndObservedSkillsMeetTheGoals) {
  const Fixture* fx = load();
  if (!fx) GTEST_SKIP() << "no grSim recording in " << kDir;
  const auto& res = fx->analysis.result;
  std::vector<const nlohmann::json*> truth_kicks;
  for (const auto& k : fx->truth["kicks"])
    if (k.value("executed", false)) truth_kicks.push_back(&k);

  // Match each labelled kick to a detected kick of the same robot within 0.3 s.
  std::vector<bool> used(res.kicks.size(), false);
  int matched = 0, outcome_ok = 0, outcome_n = 0;
  for (const auto* k : truth_kicks) {
    const auto kicker = robot_of((*k)["kicker"]);
    const std::int64_t t =
        (*k)["outcome"].value("ball_first_moved_t_ns", (*k)["t_ns"].get<std::int64_t>());
    for (std::size_t i = 0; i < res.kicks.size(); ++i) {
      if (used[i] || !(res.kicks[i].kicker == *kicker)) continue;
      if (std::abs(res.kicks[i].time.ns() - t) > 300'000'000) continue;
      used[i] = true;
      ++matched;
      const auto want = expected_outcome(*k);
      const PassEvent* pass = nullptr;
      for (const auto& p : res.passes)
        if (p.kick.time == res.kicks[i].time) pass = &p;
      ++outcome_n;
      const PassOutcome got = pass ? pass->outcome : PassOutcome::kOther;
      if (got == want) ++outcome_ok;
      std::printf("kick %-6s %s%u: label %-28s -> %s\n", (*k)["kind"].get<std::string>().c_str(),
                  kicker->team == world::TeamColor::kBlue ? "b" : "y", kicker->id,
                  (*k)["outcome"]["result"].get<std::string>().c_str(), to_string(got));
      break;
    }
  }
  for (std::size_t i = 0; i < res.kicks.size(); ++i)
    if (!used[i])
      std::printf("unmatched detection: %s%u at %.2f s\n",
                  res.kicks[i].kicker.team == world::TeamColor::kBlue ? "b" : "y",
                  res.kicks[i].kicker.id,
                  (res.kicks[i].time.ns() - fx->truth["log_first_ns"].get<std::int64_t>()) * 1e-9);
  const double precision = res.kicks.empty() ? 0 : static_cast<double>(matched) / res.kicks.size();
  const double recall = truth_kicks.empty() ? 0 : static_cast<double>(matched) / truth_kicks.size();
  const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0;
  const double outcome_acc = outcome_n ? static_cast<double>(outcome_ok) / outcome_n : 0;

  // Labelled dribbles are D_M episodes of the dribbling robot.
  int dribbles = 0, dribbles_ok = 0;
  for (const auto& d : fx->truth["dribbles"]) {
    ++dribbles;
    const auto who = robot_of(d["robot"]);
    const std::int64_t s = d["start_ns"], e = d["end_ns"];
    for (const auto& ep : res.episodes) {
      if (!(ep.robot == *who) || ep.end.ns() < s || ep.start.ns() > e) continue;
      std::printf("dribble %s%u: observed %s (confidence %.2f, %.2f m)\n",
                  who->team == world::TeamColor::kBlue ? "b" : "y", who->id, to_string(ep.observed),
                  ep.confidence, ep.ball_displacement);
      if (ep.observed == ObservedSkill::kDribblingMove) {
        ++dribbles_ok;
        break;
      }
    }
  }
  const double observed_acc = dribbles ? static_cast<double>(dribbles_ok) / dribbles : 0;
  // Precision of D_M: the episodes seen as D_M that overlap a labelled dribble of their
  // robot (the recording labels dribbles only, so the other skills have no truth here).
  int seen_dm = 0, seen_dm_ok = 0;
  for (const auto& ep : res.episodes) {
    if (ep.observed != ObservedSkill::kDribblingMove) continue;
    ++seen_dm;
    for (const auto& d : fx->truth["dribbles"]) {
      const auto who = robot_of(d["robot"]);
      if (ep.robot == *who && ep.end.ns() >= d["start_ns"].get<std::int64_t>() &&
          ep.start.ns() <= d["end_ns"].get<std::int64_t>()) {
        ++seen_dm_ok;
        break;
      }
    }
  }
  std::printf("grSim s1: D_M recall %.3f (%d/%d), precision %.3f (%d/%d)\n", observed_acc,
              dribbles_ok, dribbles, seen_dm ? static_cast<double>(seen_dm_ok) / seen_dm : 0.0,
              seen_dm_ok, seen_dm);
  std::printf(
      "grSim s1: kicks detected %zu, labelled %zu, matched %d: precision %.3f recall %.3f F1 "
      "%.3f\n",
      res.kicks.size(), truth_kicks.size(), matched, precision, recall, f1);
  std::printf(
      "grSim s1: pass outcome accuracy %.3f (%d/%d); labelled dribbles seen as D_M %.3f (%d/%d)\n",
      outcome_acc, outcome_ok, outcome_n, observed_acc, dribbles_ok, dribbles);
  EXPECT_GE(f1, 0.95);
  EXPECT_GE(outcome_acc, 0.90);
  EXPECT_GE(observed_acc, 0.80);
}

}  // namespace
}  // namespace skillscope::analyzers
