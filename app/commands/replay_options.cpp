#include "app/commands/replay_options.h"

#include "app/commands/project_config.h"

namespace skillscope::app {

Result<replay::ReplayOptions> replay_options(const std::string& config_path,
                                             const std::string& world) {
  auto cfg = load_project_config(config_path);
  if (!cfg) return cfg.error();
  replay::ReplayOptions o;
  o.analyzers = cfg->analyzers;
  o.skills = cfg->skills;
  o.config_hash = cfg->hash;
  o.world.fusion = cfg->fusion;  // as analyze and decisions fuse
  if (auto s = world::parse_world_source(world, o.world); !s) return s.error();
  return o;
}

Result<replay::VariantOptions> variant_options(const std::string& config_path) {
  auto cfg = load_project_config(config_path);
  if (!cfg) return cfg.error();
  replay::VariantOptions v;
  v.skills = cfg->skills;
  v.config_hash = cfg->hash;
  v.name = config_path;
  return v;
}

}  // namespace skillscope::app
