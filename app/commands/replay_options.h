// ReplayOptions for skillscope-gui from a config file, read by the one loader of the
// commands (load_project_config), so the GUI validates a file as every command does.
#pragma once

#include <string>

#include "analyzers/replay/replay_session.h"
#include "core/common/result.h"

namespace skillscope::app {

// Empty path: the defaults. `world` is parsed as the CLI's --world.
Result<replay::ReplayOptions> replay_options(const std::string& config_path,
                                             const std::string& world = "fused");

}  // namespace skillscope::app
