// Runs a shell command and captures its exit code, standard output and standard error.
#pragma once

#include <string>

namespace skillscope::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

CommandResult run_command(const std::string& command_line);
// Quotes one argument for /bin/sh.
std::string shell_quote(const std::string& arg);

}  // namespace skillscope::testing
