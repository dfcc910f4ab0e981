// Subcommands of the `skillscope` CLI; each file registers one.
#pragma once

#include <CLI/CLI.hpp>

#include "core/common/result.h"

namespace skillscope::app {

// Exit codes (docs/cli.md): 0 ok (warnings allowed), 1 failed or damaged input, 2 usage.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

// The exit code an error calls for: 2 for a usage error (an impossible argument), 1 for
// everything else (damaged input, a missing file, a bad config, a failed write).
inline int exit_code_for(const Error& e) {
  return e.code == ErrorCode::kInvalidArgument ? kExitUsage : kExitFailed;
}

// Each adds its subcommand to `app`; its callback stores the exit code in `exit_code`.
void add_info_command(CLI::App& app, int& exit_code);
void add_index_command(CLI::App& app, int& exit_code);
void add_cut_command(CLI::App& app, int& exit_code);
void add_frames_command(CLI::App& app, int& exit_code);
void add_config_command(CLI::App& app, int& exit_code);
void add_analyze_command(CLI::App& app, int& exit_code);
void add_stats_command(CLI::App& app, int& exit_code);
void add_events_command(CLI::App& app, int& exit_code);
void add_decisions_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_fit_play_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);
void add_live_command(CLI::App& app, int& exit_code);
void add_send_command(CLI::App& app, int& exit_code);
void add_sim_command(CLI::App& app, int& exit_code);
// `sim match`, added under the `sim` command.
void add_sim_match_command(CLI::App& sim, int& exit_code);
// `sim table2` and `sim table3`.
void add_sim_table_commands(CLI::App& sim, int& exit_code);

}  // namespace skillscope::app
