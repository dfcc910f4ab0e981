#include "analyzers/replay/replay_config.h"

#include "analyzers/config_from_proto.h"
#include "core/skills/config_io.h"

namespace skillscope::replay {

Result<ReplayOptions> replay_options(const std::string& config_path, const std::string& world) {
  config::Config cfg;
  if (!config_path.empty()) {
    auto loaded = skills::load_config_file(config_path);
    if (!loaded) return loaded.error();
    cfg = loaded.value();
  }
  if (auto s = analyzers::validate_analyzer_config(cfg.analyzers(), config_path.empty() ? "defaults" : config_path); !s) {
    return s.error();
  }
  const config::Config full = skills::with_defaults(cfg);
  ReplayOptions o;
  o.analyzers = analyzers::analyzer_config_from(full.analyzers());
  o.skills = skills::SkillsConfig::from_proto(full.skills());
  o.config_hash = skills::config_hash_hex(cfg);
  if (auto s = world::parse_world_source(world, o.world); !s) return s.error();
  return o;
}

}  // namespace skillscope::replay
