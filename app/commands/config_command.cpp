// `skillscope config --defaults | --check FILE | diff A B`: print the defaults, validate a
// config, or list the fields where two configs differ.
#include <iostream>
#include <memory>
#include <string>

#include "app/commands/commands.h"
#include "core/config/project_config.h"
#include "core/skills/config_io.h"

namespace skillscope::app {
namespace {

// `config diff A B`: every field whose value differs (defaults filled in), with both values.
void add_config_diff(CLI::App& config, int& exit_code) {
  auto* diff = config.add_subcommand(
      "diff", "Print the fields where two config files differ, with both values");
  auto files = std::make_shared<std::vector<std::string>>();
  diff->add_option("FILES", *files, "Two config files (.pbtxt), or 'default' for the defaults")
      ->required()
      ->expected(2);
  diff->callback([files, &exit_code] {
    std::vector<project::ProjectConfig> cfgs;
    for (const auto& f : *files) {
      auto cfg = project::load_project_config(f == "default" ? std::string() : f);
      if (!cfg) {
        std::cerr << "skillscope config diff: " << cfg.error().to_string() << "\n";
        exit_code = exit_code_for(cfg.error());
        return;
      }
      cfgs.push_back(std::move(cfg.value()));
    }
    const auto diffs = skills::config_diff(cfgs[0].proto, cfgs[1].proto);
    std::cout << "# " << (*files)[0] << " (" << cfgs[0].hash << ") -> " << (*files)[1] << " ("
              << cfgs[1].hash << "): " << diffs.size()
              << (diffs.size() == 1 ? " field differs\n" : " fields differ\n");
    for (const auto& d : diffs) std::cout << d.field << ": " << d.a << " -> " << d.b << "\n";
    exit_code = kExitOk;
  });
}

}  // namespace

void add_config_command(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("config", "Print the default configuration or check a config file");
  auto defaults = std::make_shared<bool>(false);
  auto check = std::make_shared<std::string>();
  auto* d = cmd->add_flag("--defaults", *defaults,
                          "Print every parameter with its default (text format)");
  auto* c = cmd->add_option("--check", *check, "Parse and validate a config file (.pbtxt)");
  d->excludes(c);
  add_config_diff(*cmd, exit_code);
  cmd->callback([cmd, defaults, check, &exit_code] {
    if (cmd->got_subcommand("diff")) return;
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
    auto cfg = project::load_project_config(*check);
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
