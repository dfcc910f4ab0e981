// ReplayOptions (and config B of the variant view) from a config file, read by the one
// project-config loader (project::load_project_config), so the GUI validates a file as
// every command does.
#pragma once

#include <string>

#include "analyzers/replay/replay_session.h"
#include "analyzers/replay/variant_run.h"
#include "core/common/result.h"

namespace skillscope::replay {

// Empty path: the defaults. `world` is parsed as the CLI's --world.
Result<ReplayOptions> options_from_config(const std::string& config_path,
                                          const std::string& world = "fused");

// Config B of the GUI's variant view from a file: its skills and hash (the rest of
// VariantOptions is the window's to fill).
Result<VariantOptions> variant_options_from_config(const std::string& config_path);

}  // namespace skillscope::replay
