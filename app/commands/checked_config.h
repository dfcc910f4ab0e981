// The one way every command reads a config: parse, then validate every part (skills,
// analyzers, simulator), so that `config --check` and the commands that run a config
// accept exactly the same files.
#pragma once

#include <string>

#include "core/common/result.h"
#include "skillscope_config.pb.h"

namespace skillscope::app {

// The config in `path` (the defaults when `path` is empty), with every field checked.
// A path that is not a regular file (a folder, a missing file) is an error.
Result<config::Config> load_checked_config(const std::string& path);

}  // namespace skillscope::app
