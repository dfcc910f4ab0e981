#include "analyzers/replay/replay_options.h"

#include "core/config/project_config.h"

namespace skillscope::replay {

Result<ReplayOptions> options_from_config(const std::string& config_path,
                                          const std::string& world) {
  auto cfg = project::load_project_config(config_path);
  if (!cfg) return cfg.error();
  ReplayOptions o;
  o.analyzers = cfg->analyzers;
  o.skills = cfg->skills;
  o.config_hash = cfg->hash;
  o.world.fusion = cfg->fusion;  // as analyze and decisions fuse
  if (auto s = world::parse_world_source(world, o.world); !s) return s.error();
  return o;
}

Result<VariantOptions> variant_options_from_config(const std::string& config_path) {
  auto cfg = project::load_project_config(config_path);
  if (!cfg) return cfg.error();
  VariantOptions v;
  v.skills = cfg->skills;
  v.config_hash = cfg->hash;
  v.name = config_path;
  return v;
}

}  // namespace skillscope::replay
