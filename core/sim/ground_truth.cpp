#include "core/sim/ground_truth.h"

#include <optional>

namespace skillscope::sim {
namespace {
using nlohmann::ordered_json;

ordered_json robot_json(const RobotId& r) {
  return {{"team", world::team_name(r.team)}, {"id", r.id}};
}

const char* role_of(const RobotId& r) {
  if (r == kRho) return "rho";
  if (r == kRho2) return "rho2";
  if (r == kTaker) return "taker";
  return "other";
}

std::int64_t ns_at(Timestamp start, double t) { return (start + Duration::seconds(t)).ns(); }
}  // namespace

ordered_json ground_truth_json(const std::vector<BallEvent>& events,
                               const std::vector<ActionRecord>& actions,
                               const EpisodeResult* result, Timestamp start, double duration,
                               std::uint64_t seed, std::uint64_t episode) {
  ordered_json j;
  j["format"] = "skillscope-sim-truth";
  j["version"] = 1;
  j["seed"] = seed;
  j["episode"] = episode;
  j["start_timestamp_ns"] = start.ns();
  j["duration_s"] = duration;
  if (result) {
    j["experiment"] = experiment_name(result->spec.experiment);
    j["opponent"] = taker_mode_name(result->spec.opponent);
    j["d_T_m"] = result->spec.d_T;
    j["outcome"] = outcome_name(result->outcome);
  } else {
    j["experiment"] = nullptr;
    j["outcome"] = nullptr;
  }
  j["roles"] = {
      {"rho", robot_json(kRho)}, {"rho2", robot_json(kRho2)}, {"taker", robot_json(kTaker)}};

  ordered_json all = ordered_json::array(), kicks = ordered_json::array(),
               touches = ordered_json::array();
  for (const BallEvent& e : events) {
    ordered_json ev = {{"t_s", e.time},
                       {"timestamp_ns", ns_at(start, e.time)},
                       {"kind", ball_event_name(e.kind)},
                       {"robot", robot_json(e.robot)},
                       {"role", role_of(e.robot)},
                       {"ball_speed_mps", e.speed}};
    all.push_back(ev);
    if (e.kind == BallEventKind::kKick) kicks.push_back(ev);
    if (e.kind == BallEventKind::kTouch || e.kind == BallEventKind::kDribbleStart) {
      touches.push_back(ev);
    }
  }
  j["events"] = all;
  j["kicks"] = kicks;
  j["touches"] = touches;

  // Reception (success), steal and the ball leaving the field, as the judge saw them.
  ordered_json reception = nullptr, steal = nullptr, out = nullptr;
  if (result && result->outcome == Outcome::kSuccess) {
    reception = {
        {"t_s", result->duration},
        {"timestamp_ns", ns_at(start, result->duration)},
        {"receiver", robot_json(kRho2)},
        {"pass_kick_t_s", result->pass_time ? ordered_json(*result->pass_time) : ordered_json()}};
  }
  if (result && result->outcome == Outcome::kSteal) {
    steal = {{"by", robot_json(kTaker)},
             {"contact_start_t_s",
              result->steal_start ? ordered_json(*result->steal_start) : ordered_json()},
             {"t_s", result->duration},
             {"timestamp_ns", ns_at(start, result->duration)}};
  }
  if (result && result->outcome == Outcome::kOutOfBounds) {
    out = {{"t_s", result->duration}, {"timestamp_ns", ns_at(start, result->duration)}};
  }
  j["reception"] = reception;
  j["steal"] = steal;
  j["out_of_bounds"] = out;

  // What each actor did per control step: the label is the skill executed by rho once a
  // skill-driven actor plays it ("kick" for the baseline policy).
  ordered_json acts = ordered_json::array();
  for (const ActionRecord& a : actions) {
    acts.push_back({{"t_s", a.time},
                    {"timestamp_ns", ns_at(start, a.time)},
                    {"robot", robot_json(a.robot)},
                    {"role", role_of(a.robot)},
                    {"skill", a.label},
                    {"dribbler", a.dribbler},
                    {"kick_armed", a.kick_armed}});
  }
  j["actions"] = acts;
  return j;
}

}  // namespace skillscope::sim
