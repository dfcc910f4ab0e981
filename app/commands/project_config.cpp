#include "app/commands/project_config.h"

#include "analyzers/config_from_proto.h"
#include "app/commands/checked_config.h"
#include "core/skills/config_io.h"
#include "core/world/fusion_config_io.h"

namespace skillscope::app {

Result<ProjectConfig> load_project_config(const std::string& path) {
  // A regular file, parsed, its skills, analyzers and simulator parts validated.
  auto checked = load_checked_config(path);
  if (!checked) return checked.error();
  ProjectConfig out;
  out.proto = std::move(checked.value());
  const std::string source = path.empty() ? "defaults" : path;
  auto sim = sim::sim_settings_from(out.proto.sim(), source);
  if (!sim) return Error(sim.error()).with_code(ErrorCode::kInvalidConfig);
  if (Status st = world::validate_fusion_config(out.proto.fusion(), source); !st) {
    return Error(st.error()).with_code(ErrorCode::kInvalidConfig);
  }
  out.hash = skills::config_hash_hex(out.proto);
  out.skills = skills::SkillsConfig::from_proto(out.proto.skills());
  out.analyzers = analyzers::analyzer_config_from(out.proto.analyzers());
  out.sim = std::move(sim.value());
  out.fusion = world::fusion_config_from(out.proto.fusion());
  return out;
}

}  // namespace skillscope::app
