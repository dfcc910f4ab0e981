// The tunables of a match's ground truth (match_truth.h).
#pragma once

#include "core/sim/match/maneuver_tracker.h"
#include "skillscope_sim.pb.h"

namespace skillscope::sim {

struct TruthParams {
  // Defaults: config::MatchTruthConfig (proto/skillscope_sim.proto), their single source.
  static const config::MatchTruthConfig& proto_defaults() {
    return config::MatchTruthConfig::default_instance();
  }
  double kicker_grace = proto_defaults().kicker_grace();  // s the kicker's own touches do not count
  // s: taking the ball this soon after the other team dribbled it
  double steal_window = proto_defaults().steal_window();
  // s: a goal this soon after a touch of a kicked ball counts for the kick
  double deflect_window = proto_defaults().deflect_window();
  ManeuverParams maneuvers;
};

}  // namespace skillscope::sim
