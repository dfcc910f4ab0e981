// The fusion's part of the project config (proto/skillscope_config.proto, FusionConfig):
// range checks and translation to world::FusionConfig (the proto holds the defaults;
// default_fusion_config() is fusion_config_from of an empty message).
#pragma once

#include <string>

#include "core/common/result.h"
#include "core/world/fusion_config.h"
#include "skillscope_config.pb.h"

namespace skillscope::world {

// Every field in range; the error names it, e.g. "fusion.ball_max_speed".
Status validate_fusion_config(const config::FusionConfig& m, const std::string& source);

// Unset fields take the proto defaults.
FusionConfig fusion_config_from(const config::FusionConfig& m);

}  // namespace skillscope::world
