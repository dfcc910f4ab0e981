// ReplayOptions for skillscope-gui from a config file, read by the one loader of the
// commands (load_project_config), so the GUI validates a file as every command does.
#pragma once

#include <string>

#include "analyzers/replay/replay_session.h"
#include "analyzers/replay/variant_run.h"
#include "core/common/result.h"

namespace skillscope::app {

// Empty path: the defaults. `world` is parsed as the CLI's --world.
Result<replay::ReplayOptions> replay_options(const std::string& config_path,
                                             const std::string& world = "fused");

// Config B of the GUI's variant view from a file: its skills and hash (the rest of
// VariantOptions is the window's to fill).
Result<replay::VariantOptions> variant_options(const std::string& config_path);

}  // namespace skillscope::app
