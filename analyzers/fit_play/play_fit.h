// A team's play estimated from its samples (play_samples.h): each parameter of the
// simulator's TeamPlayConfig that the log shows, with a bootstrap standard error and 95%
// interval, and for the others why the log cannot tell them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analyzers/fit_play/play_samples.h"

namespace skillscope::analyzers::fit_play {

struct ParamFit {
  std::string field;              // the TeamPlayConfig field ("press_rate")
  std::string unit;               // "m", "s", "m/s", "m/s^2", "" for a share, "bool"
  std::optional<double> value;    // nullopt: not estimated (`note` says why)
  double se = 0, lo = 0, hi = 0;  // bootstrap standard error and 95% percentile interval
  int samples = 0;                // spells, free kicks or motion blocks it rests on
  std::string note;               // what it was measured on, or why not
  // False: shown in the table but left out of the config part, because its check on
  // simulated matches of known play failed (`note` says so; docs/analyzers.md).
  bool written = true;
};

struct TeamFit {
  world::TeamColor team = world::TeamColor::kYellow;
  int spells = 0;             // the opponents' spells of possession looked at
  int opponent_episodes = 0;  // the opponents' episodes in running play
  // Set when nothing could be fitted (e.g. the opponents never held the ball).
  std::optional<std::string> problem;
  std::vector<ParamFit> params;  // in TeamPlayConfig order, max_speed and max_accel last
  const ParamFit* find(const std::string& field) const;
};

TeamFit fit_team(const TeamSamples& samples, world::TeamColor team, const FitOptions& options);

}  // namespace skillscope::analyzers::fit_play
