#include "app/commands/project_config.h"

#include "analyzers/config_from_proto.h"
#include "core/skills/config_io.h"
#include "core/world/fusion_config_io.h"

namespace skillscope::app {

Result<ProjectConfig> load_project_config(const std::string& path) {
  ProjectConfig out;
  if (!path.empty()) {
    auto loaded = skills::load_config_file(path);  // parses and validates the skills part
    if (!loaded) return loaded.error();
    out.proto = std::move(loaded.value());
  }
  const std::string source = path.empty() ? "defaults" : path;
  if (Status st = analyzers::validate_analyzer_config(out.proto.analyzers(), source); !st) {
    return st.error();
  }
  auto sim = sim::sim_settings_from(out.proto.sim(), source);  // validates the sim part
  if (!sim) return sim.error();
  if (Status st = world::validate_fusion_config(out.proto.fusion(), source); !st) return st.error();
  out.hash = skills::config_hash_hex(out.proto);
  out.skills = skills::SkillsConfig::from_proto(out.proto.skills());
  out.analyzers = analyzers::analyzer_config_from(out.proto.analyzers());
  out.sim = std::move(sim.value());
  out.fusion = world::fusion_config_from(out.proto.fusion());
  return out;
}

}  // namespace skillscope::app
