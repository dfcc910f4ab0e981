// A fit's outputs: the config part `sim match` and `compare` read (a project config with
// sim { match { yellow_play { ... } blue_play { ... } } }), a readable table, JSON.
#pragma once

#include <string>
#include <vector>

#include "analyzers/fit_play/play_fit.h"
#include "core/common/result.h"

namespace skillscope::analyzers::fit_play {

// The config part of the fitted parameters (those without a value are left out), after
// checking each against the range proto/skillscope_sim.proto declares for it: a value
// out of range is an error naming it ("sim.match.blue_play.max_speed"), nothing is
// written. `source` names what the part is made from, for the error.
Result<std::string> to_pbtxt(const std::vector<TeamFit>& fits, const std::string& source);

// "How does this team defend?": one row per parameter with its value, 95% interval,
// samples and what it rests on (or why it is not estimated).
std::string to_table(const std::vector<TeamFit>& fits, const std::vector<std::string>& logs);

std::string to_json(const std::vector<TeamFit>& fits, const std::vector<std::string>& logs);

}  // namespace skillscope::analyzers::fit_play
