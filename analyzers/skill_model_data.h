// The built-in observed-skill model's JSON text (analyzers/models/observed_skill.json,
// embedded by the build).
#pragma once

#include <string_view>

namespace skillscope::analyzers {

extern const std::string_view kBuiltInSkillModel;

}  // namespace skillscope::analyzers
