// `skillscope fit-play LOG|DIR... [--team blue|yellow] [-o PART.pbtxt] [--format
// text|pbtxt|json] [--config F]`: each team's play (how it defends, its robots' motion
// limits) fitted to the logged play, as the config part `sim match` and `compare` read
// and as a table (docs/analyzers.md, "Fitted team play").
#include <fstream>
#include <iostream>

#include "analyzers/fit_play/fit_format.h"
#include "analyzers/fit_play/fit_logs.h"
#include "app/commands/commands.h"
#include "app/commands/log_inputs.h"
#include "core/config/project_config.h"

namespace skillscope::app {
namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string team, output, format = "text", config;
};

int run(const Args& a) {
  namespace fp = analyzers::fit_play;
  auto cfg = project::load_project_config(a.config);
  if (!cfg) {
    std::cerr << "skillscope fit-play: " << cfg.error().to_string() << "\n";
    return exit_code_for(cfg.error());
  }
  std::vector<std::string> missing;
  const auto logs = expand_log_inputs(a.inputs, missing);
  for (const auto& m : missing) {
    std::cerr << "skillscope fit-play: " << m << ": no such file or folder\n";
  }
  if (!missing.empty()) return kExitFailed;
  if (logs.empty()) {
    std::cerr << "skillscope fit-play: no logs to fit\n";
    return kExitFailed;
  }
  fp::FitLogsOptions opt;
  opt.analysis.config = cfg->analyzers;
  opt.analysis.world.fusion = cfg->fusion;
  if (!a.team.empty())
    opt.team = a.team == "blue" ? world::TeamColor::kBlue : world::TeamColor::kYellow;
  bool damaged = false;
  opt.on_problem = [&damaged](const Error& e) {
    std::cerr << "skillscope fit-play: " << e.to_string() << "\n";
    if (e.severity == Severity::kError) damaged = true;
  };
  auto fits = fp::fit_logs(logs, opt);
  if (!fits) {
    std::cerr << "skillscope fit-play: " << fits.error().to_string() << "\n";
    return kExitFailed;
  }
  const std::string source = logs.size() == 1 ? logs[0] : std::to_string(logs.size()) + " logs";
  auto part = fp::to_pbtxt(*fits, source);
  if (!part) {
    std::cerr << "skillscope fit-play: " << part.error().to_string() << "\n";
    return kExitFailed;
  }
  bool fitted_any = false;
  for (const auto& f : *fits) {
    if (f.problem) {
      std::cerr << "skillscope fit-play: " << world::team_name(f.team)
                << ": nothing fitted: " << *f.problem << "\n";
    } else {
      fitted_any = true;
    }
  }
  if (!a.output.empty()) {
    std::ofstream out(a.output);
    out << *part;
    if (!out.flush()) {
      std::cerr << "skillscope fit-play: " << a.output << ": cannot write the config part\n";
      return kExitFailed;
    }
  }
  if (a.format == "pbtxt") {
    std::cout << *part;
  } else if (a.format == "json") {
    std::cout << fp::to_json(*fits, logs);
  } else {
    std::cout << fp::to_table(*fits, logs);
  }
  return fitted_any && !damaged ? kExitOk : kExitFailed;
}

}  // namespace

void add_fit_play_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "fit-play", "Fit each team's play (how it defends, its motion limits) to logged play");
  auto a = std::make_shared<Args>();
  cmd->add_option("LOGS", a->inputs,
                  "Log files, or folders whose *.log, *.log.gz and *.gz files are read; their "
                  "samples are pooled per team")
      ->required();
  cmd->add_option("--team", a->team, "Fit only this team")
      ->check(CLI::IsMember({"yellow", "blue"}));
  cmd->add_option("-o,--output", a->output,
                  "Write the fitted config part (sim { match { yellow_play/blue_play } }) here");
  cmd->add_option("--format", a->format, "What to print: the table, the config part or JSON")
      ->check(CLI::IsMember({"text", "pbtxt", "json"}));
  cmd->add_option("--config", a->config,
                  "Configuration in protobuf text format whose analyzers and fusion parts read "
                  "the logs (default: built-in defaults)");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace skillscope::app
