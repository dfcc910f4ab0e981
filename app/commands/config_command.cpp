// `skillscope config --defaults | --check FILE`: print the defaults, or validate a config.
#include <iostream>
#include <memory>
#include <string>

#include "app/commands/commands.h"
#include "app/commands/project_config.h"
#include "core/skills/config_io.h"

namespace skillscope::app {

void add_config_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("config", "Print the default configuration or check a config file");
  auto defaults = std::make_shared<bool>(false);
  auto check = std::make_shared<std::string>();
  auto* d = cmd->add_flag("--defaults", *defaults, "Print every parameter with its default (text format)");
  auto* c = cmd->add_option("--check", *check, "Parse and validate a config file (.pbtxt)");
  d->excludes(c);
  cmd->callback([defaults, check, &exit_code] {
    if (*defaults) {
      std::cout << skills::config_to_text(config::Config());
      exit_code = kExitOk;
      return;
    }
    if (check->empty()) {
      std::cerr << "skillscope config: give --defaults or --check FILE\n";
      exit_code = kExitUsage;
      return;
    }
    auto cfg = load_project_config(*check);
    if (!cfg) {
      std::cerr << "skillscope config: " << cfg.error().to_string() << "\n";
      exit_code = exit_code_for(cfg.error());
      return;
    }
    std::cout << *check << ": ok, config hash " << cfg->hash << "\n";
    exit_code = kExitOk;
  });
}

}  // namespace skillscope::app
