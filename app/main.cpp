// skillscope: SSL log analysis from the command line.
#include <CLI/CLI.hpp>

#include "app/commands/commands.h"
#include "app/commands/option_checks.h"

int main(int argc, char** argv) {
  using namespace skillscope::app;
  CLI::App app{"skillscope: RoboCup SSL log analysis and skill replay"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(SKILLSCOPE_VERSION));
  int exit_code = kExitOk;
  add_info_command(app, exit_code);
  add_index_command(app, exit_code);
  add_cut_command(app, exit_code);
  add_frames_command(app, exit_code);
  add_config_command(app, exit_code);
  add_analyze_command(app, exit_code);
  add_stats_command(app, exit_code);
  add_events_command(app, exit_code);
  add_decisions_command(app, exit_code);
  add_compare_command(app, exit_code);
  add_fit_play_command(app, exit_code);
  add_report_command(app, exit_code);
  add_sim_command(app, exit_code);
  add_live_command(app, exit_code);
  add_send_command(app, exit_code);
  reject_non_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitUsage;
  }
  return exit_code;
}
