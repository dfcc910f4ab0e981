// The config a `skillscope sim` run uses: skills (the approaches, the match's robots) and
// the simulator's part, from one optional .pbtxt file.
#pragma once

#include <optional>
#include <string>

#include "core/sim/sim_config_io.h"
#include "core/skills/skills_config.h"
#include "skillscope_config.pb.h"

namespace skillscope::app {

struct SimRunConfig {
  config::Config proto;  // as read (unset fields default)
  skills::SkillsConfig skills;
  sim::SimSettings sim;
};

// Reads and validates `path` (the defaults when empty); on an error prints it after
// `command` ("skillscope sim table2: ...") and returns nullopt.
std::optional<SimRunConfig> load_sim_run_config(const std::string& path,
                                                const std::string& command);

}  // namespace skillscope::app
