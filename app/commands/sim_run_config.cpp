#include "app/commands/sim_run_config.h"

#include <iostream>

#include "app/commands/checked_config.h"
#include "core/skills/config_io.h"

namespace skillscope::app {

std::optional<SimRunConfig> load_sim_run_config(const std::string& path, const std::string& command) {
  SimRunConfig out;
  auto loaded = load_checked_config(path);
  if (!loaded) {
    std::cerr << command << ": " << loaded.error().to_string() << "\n";
    return std::nullopt;
  }
  out.proto = std::move(loaded.value());
  auto sim = sim::sim_settings_from(out.proto.sim(), path.empty() ? "defaults" : path);
  if (!sim) {
    std::cerr << command << ": " << sim.error().to_string() << "\n";
    return std::nullopt;
  }
  out.skills = skills::SkillsConfig::from_proto(out.proto.skills());
  out.sim = std::move(sim.value());
  return out;
}

}  // namespace skillscope::app
