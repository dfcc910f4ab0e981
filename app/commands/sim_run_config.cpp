#include "app/commands/sim_run_config.h"

#include <iostream>

#include "core/config/project_config.h"

namespace skillscope::app {

std::optional<SimRunConfig> load_sim_run_config(const std::string& path,
                                                const std::string& command) {
  auto cfg = project::load_project_config(path);
  if (!cfg) {
    std::cerr << command << ": " << cfg.error().to_string() << "\n";
    return std::nullopt;
  }
  return SimRunConfig{std::move(cfg->proto), std::move(cfg->skills), std::move(cfg->sim)};
}

}  // namespace skillscope::app
