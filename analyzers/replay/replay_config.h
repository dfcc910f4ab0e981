// ReplayOptions from a config file (or the defaults), validated as `analyze` validates it.
#pragma once

#include <string>

#include "analyzers/replay/replay_session.h"
#include "core/common/result.h"

namespace skillscope::replay {

// Empty path: the built-in defaults. `world` is parsed as the CLI's --world.
Result<ReplayOptions> replay_options(const std::string& config_path, const std::string& world = "fused");

}  // namespace skillscope::replay
