// The one project-config loader of the commands and the GUI: reads a .pbtxt file (or takes
// the defaults), validates every part of it the same way (skills, analyzers, simulator,
// fusion), and returns the typed configuration of each part with the file's hash.
#pragma once

#include <string>

#include "analyzers/analyzer_config.h"
#include "core/common/result.h"
#include "core/sim/sim_config_io.h"
#include "core/skills/skills_config.h"
#include "core/world/fusion_config.h"
#include "skillscope_config.pb.h"

namespace skillscope::project {

struct ProjectConfig {
  config::Config proto;  // as read (unset fields default)
  std::string hash;      // skills::config_hash_hex(proto): what results carry
  skills::SkillsConfig skills;
  analyzers::AnalyzerConfig analyzers = analyzers::default_analyzer_config();
  sim::SimSettings sim;
  world::FusionConfig fusion = world::default_fusion_config();
};

// `path` empty: the defaults. Errors name the file and the field, as `config --check`, and
// carry their kind (kNotFound: a missing file; kInvalidConfig: a folder, an invalid field).
Result<ProjectConfig> load_project_config(const std::string& path);

// A simulator config part on its own, e.g. the team plays `skillscope fit-play -o` writes and
// `compare --play` reads (`match { yellow_play { ... } blue_play { ... } }`): a SimConfig
// in text format, checked as the sim part of a project config; errors name the file, the
// line and the field (`sim.match.blue_play.press_rate = 2 is out of range`).
Result<config::SimConfig> load_sim_part(const std::string& path);

}  // namespace skillscope::project
